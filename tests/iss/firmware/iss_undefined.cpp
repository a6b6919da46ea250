// An undefined instruction (UDF) after a console line.
#include <cstdio>

int main() {
    std::printf("before the undefined instruction\n");
    std::fflush(stdout);
    asm volatile(".word 0xe7f000f0");
    return 0;
}
