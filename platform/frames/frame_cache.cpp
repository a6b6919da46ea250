#include "platform/frames/frame_cache.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdlib.h>  // mkstemp
#include <unistd.h>

#include "platform/host/fnv1a.hpp"

namespace orbvp {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'o', 'r', 'b', 'v', 'p', 'g', 'y', '1'};  // a new layout gets a new tag

struct Header {
    char magic[8];
    std::int32_t width, height;
};

}  // namespace

std::string FrameCache::entry(const std::string& file, int width, int height) const {
    if (folder_.empty()) return "";
    std::error_code ec;
    const fs::path path = fs::absolute(file, ec).lexically_normal();
    const auto size = fs::file_size(path, ec);
    if (ec) return "";
    const auto mtime = fs::last_write_time(path, ec).time_since_epoch().count();
    if (ec) return "";
    const std::string key = path.string() + "\n" + std::to_string(size) + "\n" + std::to_string(mtime) + "\n" +
                            std::to_string(width) + "x" + std::to_string(height);
    return (fs::path(folder_) / (fnv1a(key) + ".gray")).string();
}

std::optional<GrayImage> FrameCache::load(const std::string& file, int width, int height) const {
    const std::string name = entry(file, width, height);
    if (name.empty()) return std::nullopt;
    std::ifstream in(name, std::ios::binary);
    Header h{};
    if (!in.read(reinterpret_cast<char*>(&h), sizeof h) || std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 ||
        h.width <= 0 || h.height <= 0 || (width && (h.width != width || h.height != height)))
        return std::nullopt;
    GrayImage g(h.width, h.height);
    if (!in.read(reinterpret_cast<char*>(g.pixels.data()), std::streamsize(g.pixels.size())) ||
        in.peek() != std::char_traits<char>::eof())
        return std::nullopt;
    return g;
}

bool FrameCache::store(const std::string& file, int width, int height, const GrayImage& image) const {
    const std::string name = entry(file, width, height);
    if (name.empty()) return false;
    std::error_code ec;
    fs::create_directories(folder_, ec);
    std::string tmp = name + ".XXXXXX";
    const int fd = ::mkstemp(tmp.data());
    if (fd < 0) return false;
    Header h{};
    std::memcpy(h.magic, kMagic, sizeof kMagic);
    h.width = image.width;
    h.height = image.height;
    bool ok = ::write(fd, &h, sizeof h) == ssize_t(sizeof h);
    for (std::size_t done = 0; ok && done < image.pixels.size();) {
        const ssize_t n = ::write(fd, image.pixels.data() + done, image.pixels.size() - done);
        ok = n > 0;
        done += ok ? std::size_t(n) : 0;
    }
    ok = ::close(fd) == 0 && ok;
    ok = ok && std::rename(tmp.c_str(), name.c_str()) == 0;
    if (!ok) fs::remove(tmp, ec);
    return ok;
}

}  // namespace orbvp
