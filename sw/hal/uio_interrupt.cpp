#include "sw/hal/uio_interrupt.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include "sw/hal/mapped_window.hpp"

namespace orbvp::sw {

UioInterrupt::UioInterrupt(const std::string& device, bool unmask_by_write)
    : device_(device), unmask_(unmask_by_write) {
    fd_ = ::open(device.c_str(), O_RDWR | O_CLOEXEC);
    if (fd_ < 0) throw MmioError(device + ": cannot open the interrupt (" + std::strerror(errno) + ")");
}

UioInterrupt::UioInterrupt(UioInterrupt&& o) noexcept : device_(std::move(o.device_)), fd_(o.fd_), unmask_(o.unmask_) {
    o.fd_ = -1;
}

UioInterrupt::~UioInterrupt() {
    if (fd_ >= 0) ::close(fd_);
}

bool UioInterrupt::wait(double timeout_s) {
    if (unmask_) {
        const std::uint32_t one = 1;
        if (::write(fd_, &one, sizeof one) != ssize_t(sizeof one))
            throw MmioError(device_ + ": cannot re-enable the interrupt (" + std::strerror(errno) + ")");
    }
    // poll(2) bounds the wait; the read then returns at once with the interrupt count.
    const int timeout_ms = std::isinf(timeout_s) ? -1 : int(std::ceil(std::clamp(timeout_s, 0.0, 2e6) * 1e3));
    pollfd p{fd_, POLLIN, 0};
    int ready;
    do ready = ::poll(&p, 1, timeout_ms);
    while (ready < 0 && errno == EINTR);
    if (ready < 0) throw MmioError(device_ + ": waiting for the interrupt failed (" + std::strerror(errno) + ")");
    if (ready == 0) return false;
    std::uint32_t count = 0;
    ssize_t n;
    do n = ::read(fd_, &count, sizeof count);
    while (n < 0 && errno == EINTR);
    if (n != ssize_t(sizeof count))
        throw MmioError(device_ + ": reading the interrupt failed (" + (n < 0 ? std::strerror(errno) : "short read") +
                        ")");
    return true;
}

}  // namespace orbvp::sw
