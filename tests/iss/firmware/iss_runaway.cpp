// A loop that never touches a device again.
#include <cstdio>

int main() {
    std::printf("entering the loop\n");
    std::fflush(stdout);
    for (volatile unsigned i = 0;; i = i + 1) {
    }
}
