#include "modules/common/image_io.hpp"

#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <memory>
#include <spng.h>
#include <vector>

#include <jpeglib.h>
#include <zlib.h>

#include "tlm/config/input_file.hpp"

namespace orbvp {
namespace {

enum class Format { Png, Jpeg, Pgm };

// The largest image file read: a 16-bit PGM of kMaxDecodedSide a side, with room for its header.
constexpr std::uintmax_t kMaxImageFileBytes = 2ull * kMaxDecodedSide * kMaxDecodedSide + (1u << 20);

std::vector<unsigned char> read_bytes(const std::string& path) {
    std::vector<unsigned char> bytes;
    try {
        bytes = read_input_bytes(path, "file", kMaxImageFileBytes);
    } catch (const FileError& e) {
        throw ImageError(e.what());
    }
    if (bytes.empty()) throw ImageError(path + ": file is empty");
    return bytes;
}

Format format_of(const std::string& path, const std::vector<unsigned char>& b) {
    static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (b.size() >= 8 && std::memcmp(b.data(), png, 8) == 0) return Format::Png;
    if (b.size() >= 2 && b[0] == 0xFF && b[1] == 0xD8) return Format::Jpeg;
    if (b.size() >= 2 && b[0] == 'P' && b[1] == '5') return Format::Pgm;
    throw ImageError(path + ": not a readable image (expected PNG, JPEG or binary PGM)");
}

void check_size(const std::string& path, long long w, long long h) {
    if (w < 1 || h < 1 || w > kMaxDecodedSide || h > kMaxDecodedSide)
        throw ImageError(path + ": header claims " + std::to_string(w) + "x" + std::to_string(h) +
                         " pixels; orbvp reads images of 1.." + std::to_string(kMaxDecodedSide) + " pixels a side");
}

// The gray value OpenCV 4.6's cvtColor(BGR2GRAY) gives for 8-bit samples: BT.601 weights in Q15
// (its vectorised path), rounded; checked equal on all 2^24 colours.
std::uint8_t gray_of(unsigned r, unsigned g, unsigned b) {
    return std::uint8_t((r * 9798u + g * 19235u + b * 3735u + 16384u) >> 15);
}
// OpenCV's convertTo(CV_8U, 1/257) of a 16-bit sample: rounded to nearest (no ties occur).
std::uint8_t to8(unsigned v16) { return std::uint8_t(std::lround(double(v16) / 257.0)); }

// --- PNG ---------------------------------------------------------------------------------

std::uint32_t be32(const std::vector<unsigned char>& b, std::size_t at) {
    return std::uint32_t(b[at]) << 24 | std::uint32_t(b[at + 1]) << 16 | std::uint32_t(b[at + 2]) << 8 | b[at + 3];
}

struct SpngCtx {
    spng_ctx* ctx = spng_ctx_new(0);
    ~SpngCtx() { spng_ctx_free(ctx); }
};

spng_ihdr png_header(const std::string& path, const std::vector<unsigned char>& b, SpngCtx& c) {
    if (!c.ctx) throw std::bad_alloc();
    spng_set_png_buffer(c.ctx, b.data(), b.size());
    spng_set_image_limits(c.ctx, kMaxDecodedSide, kMaxDecodedSide);
    spng_ihdr ihdr{};
    if (b.size() >= 24) {  // the IHDR's own fields, so a huge claim gets its numbers in the message
        check_size(path, be32(b, 16), be32(b, 20));
    }
    if (const int e = spng_get_ihdr(c.ctx, &ihdr))
        throw ImageError(path + ": not a readable PNG (" + spng_strerror(e) + ")");
    return ihdr;
}

void check_png_trailer(const std::string& path, const std::vector<unsigned char>& b) {
    static const unsigned char iend[8] = {'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    if (b.size() < 12 || std::memcmp(b.data() + b.size() - 8, iend, 8) != 0)
        throw ImageError(path + ": truncated PNG (no IEND chunk at the end)");
}

// Every chunk's length and CRC, up to IEND: a damaged file is refused when the frames are
// checked, before the simulation, although its pixels are decoded only when the camera needs
// them (the CRCs of a VGA frame take a tenth of a millisecond; decoding it, 4 ms).
void check_png_chunks(const std::string& path, const std::vector<unsigned char>& b) {
    for (std::size_t at = 8;;) {
        if (b.size() - at < 12 || be32(b, at) > b.size() - at - 12)
            throw ImageError(path + ": truncated PNG (a chunk runs past the end of the file)");
        const std::uint32_t len = be32(b, at);
        const std::string type(b.begin() + std::ptrdiff_t(at) + 4, b.begin() + std::ptrdiff_t(at) + 8);
        if (crc32(0, b.data() + at + 4, len + 4) != be32(b, at + 8 + len))
            throw ImageError(path + ": corrupt PNG (the CRC of its " + type + " chunk at byte " + std::to_string(at) +
                             " does not match)");
        if (type == "IEND") return;
        at += 12 + std::size_t(len);
    }
}

GrayImage decode_png(const std::string& path, const std::vector<unsigned char>& b) {
    SpngCtx c;
    const spng_ihdr h = png_header(path, b, c);
    check_png_trailer(path, b);
    const int w = int(h.width), ht = int(h.height);
    const bool gray = h.color_type == SPNG_COLOR_TYPE_GRAYSCALE || h.color_type == SPNG_COLOR_TYPE_GRAYSCALE_ALPHA;
    const bool wide = h.bit_depth == 16;
    // Gray stays gray (alpha dropped, as imread without IMREAD_UNCHANGED); colour goes through
    // RGBA and the BGR2GRAY weights; 16 bits are scaled by 1/257 first, as the old path did.
    const int fmt =
        gray ? (wide ? SPNG_FMT_GA16 : (h.color_type == SPNG_COLOR_TYPE_GRAYSCALE ? SPNG_FMT_G8 : SPNG_FMT_GA8))
             : (wide ? SPNG_FMT_RGBA16 : SPNG_FMT_RGBA8);
    std::size_t len = 0;
    if (const int e = spng_decoded_image_size(c.ctx, fmt, &len))
        throw ImageError(path + ": unsupported PNG (" + spng_strerror(e) + ")");
    std::vector<unsigned char> px(len);
    if (const int e = spng_decode_image(c.ctx, px.data(), len, fmt, 0))
        throw ImageError(path + ": corrupt or truncated PNG (" + spng_strerror(e) + ")");
    GrayImage g(w, ht);
    const std::size_t n = std::size_t(w) * std::size_t(ht);
    auto u16 = [&](std::size_t i) {
        std::uint16_t v;
        std::memcpy(&v, px.data() + 2 * i, 2);
        return unsigned(v);
    };
    for (std::size_t i = 0; i < n; ++i) {
        switch (fmt) {
        case SPNG_FMT_G8: g.pixels[i] = px[i]; break;
        case SPNG_FMT_GA8: g.pixels[i] = px[2 * i]; break;
        case SPNG_FMT_GA16: g.pixels[i] = to8(u16(2 * i)); break;
        case SPNG_FMT_RGBA8: g.pixels[i] = gray_of(px[4 * i], px[4 * i + 1], px[4 * i + 2]); break;
        default: g.pixels[i] = gray_of(to8(u16(4 * i)), to8(u16(4 * i + 1)), to8(u16(4 * i + 2))); break;
        }
    }
    return g;
}

// --- JPEG --------------------------------------------------------------------------------

// libjpeg reports fatal errors through error_exit, which must not return: it jumps back to the
// decoding function (no C++ object with a destructor lives between setjmp and the jump).
struct JpegError {
    jpeg_error_mgr mgr;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};
void jpeg_fail(j_common_ptr c) {
    auto* e = reinterpret_cast<JpegError*>(c->err);
    (*c->err->format_message)(c, e->message);
    std::longjmp(e->jump, 1);
}

void check_jpeg_trailer(const std::string& path, const std::vector<unsigned char>& b) {
    // libjpeg decodes a cut-off JPEG into a grey-padded image with only a warning: require the
    // end-of-image marker so a truncated frame is refused, not silently half-grey.
    std::size_t end = b.size();
    while (end > 2 && b[end - 1] == 0) --end;
    if (end < 4 || b[end - 2] != 0xFF || b[end - 1] != 0xD9)
        throw ImageError(path + ": truncated JPEG (no end-of-image marker)");
}

// Header only (rows == nullptr) or the whole image into *rows; returns false with e.message set.
bool jpeg_run(const std::vector<unsigned char>& b, int& w, int& h, int& channels, std::vector<unsigned char>* rows,
              JpegError& e) {
    jpeg_decompress_struct cinfo;
    cinfo.err = jpeg_std_error(&e.mgr);
    e.mgr.error_exit = jpeg_fail;
    if (setjmp(e.jump)) {
        jpeg_destroy_decompress(&cinfo);
        return false;
    }
    jpeg_create_decompress(&cinfo);
    jpeg_mem_src(&cinfo, b.data(), static_cast<unsigned long>(b.size()));
    jpeg_read_header(&cinfo, TRUE);
    w = int(cinfo.image_width);
    h = int(cinfo.image_height);
    channels = cinfo.num_components == 1 ? 1 : 3;
    if (rows && w <= kMaxDecodedSide && h <= kMaxDecodedSide) {
        // What OpenCV asks of libjpeg: gray stays gray, anything else is converted to RGB by
        // libjpeg (islow IDCT, fancy upsampling: the defaults), then to gray by BGR2GRAY.
        cinfo.out_color_space = channels == 1 ? JCS_GRAYSCALE : JCS_RGB;
        jpeg_start_decompress(&cinfo);
        rows->resize(std::size_t(w) * std::size_t(h) * std::size_t(channels));
        while (cinfo.output_scanline < cinfo.output_height) {
            JSAMPROW row = rows->data() + std::size_t(cinfo.output_scanline) * std::size_t(w) * std::size_t(channels);
            jpeg_read_scanlines(&cinfo, &row, 1);
        }
        jpeg_finish_decompress(&cinfo);
    }
    jpeg_destroy_decompress(&cinfo);
    return true;
}

ImageHeader jpeg_header(const std::string& path, const std::vector<unsigned char>& b) {
    JpegError e;
    int w = 0, h = 0, ch = 0;
    if (!jpeg_run(b, w, h, ch, nullptr, e)) throw ImageError(path + ": not a readable JPEG (" + e.message + ")");
    check_size(path, w, h);
    check_jpeg_trailer(path, b);
    return {w, h};
}

GrayImage decode_jpeg(const std::string& path, const std::vector<unsigned char>& b) {
    jpeg_header(path, b);
    JpegError e;
    int w = 0, h = 0, ch = 0;
    std::vector<unsigned char> px;
    if (!jpeg_run(b, w, h, ch, &px, e)) throw ImageError(path + ": corrupt JPEG (" + e.message + ")");
    GrayImage g(w, h);
    for (std::size_t i = 0; i < g.pixels.size(); ++i)
        g.pixels[i] = ch == 1 ? px[i] : gray_of(px[3 * i], px[3 * i + 1], px[3 * i + 2]);
    return g;
}

// --- PGM ---------------------------------------------------------------------------------
// Binary PGM ("P5", Netpbm): a text header and raw samples, a dozen lines to read; Debian's
// libnetpbm would add a library for it.

struct PgmHeader {
    long long w = 0, h = 0, maxval = 0;
    std::size_t data = 0;  // offset of the first sample
};

PgmHeader pgm_header(const std::string& path, const std::vector<unsigned char>& b) {
    PgmHeader p;
    std::size_t i = 2;
    long long* fields[] = {&p.w, &p.h, &p.maxval};
    for (long long* f : fields) {
        for (;;) {  // whitespace and # comments
            while (i < b.size() && std::isspace(b[i])) ++i;
            if (i < b.size() && b[i] == '#')
                while (i < b.size() && b[i] != '\n') ++i;
            else break;
        }
        if (i >= b.size() || !std::isdigit(b[i])) throw ImageError(path + ": not a readable PGM (bad header)");
        while (i < b.size() && std::isdigit(b[i]) && *f < (1LL << 40)) *f = *f * 10 + (b[i++] - '0');
    }
    if (i >= b.size() || !std::isspace(b[i])) throw ImageError(path + ": not a readable PGM (bad header)");
    p.data = i + 1;
    check_size(path, p.w, p.h);
    if (p.maxval < 1 || p.maxval > 65535)
        throw ImageError(path + ": PGM maxval " + std::to_string(p.maxval) + " (expected 1..65535)");
    const std::size_t need = std::size_t(p.w * p.h) * (p.maxval > 255 ? 2 : 1);
    if (b.size() - p.data < need)
        throw ImageError(path + ": truncated PGM (" + std::to_string(b.size() - p.data) +
                         " bytes of samples, expected " + std::to_string(need) + ")");
    return p;
}

GrayImage decode_pgm(const std::string& path, const std::vector<unsigned char>& b) {
    const PgmHeader p = pgm_header(path, b);
    GrayImage g(int(p.w), int(p.h));
    const unsigned char* s = b.data() + p.data;
    for (std::size_t i = 0; i < g.pixels.size(); ++i)  // 16-bit samples are big endian
        g.pixels[i] = p.maxval > 255 ? to8(unsigned(s[2 * i]) << 8 | s[2 * i + 1]) : s[i];
    return g;
}

}  // namespace

ImageHeader read_image_header(const std::string& path) {
    const std::vector<unsigned char> b = read_bytes(path);
    switch (format_of(path, b)) {
    case Format::Png: {
        SpngCtx c;
        const spng_ihdr h = png_header(path, b, c);
        check_png_trailer(path, b);
        check_png_chunks(path, b);
        return {int(h.width), int(h.height)};
    }
    case Format::Jpeg: return jpeg_header(path, b);
    case Format::Pgm: {
        const PgmHeader p = pgm_header(path, b);
        return {int(p.w), int(p.h)};
    }
    }
    return {};
}

GrayImage load_gray_image(const std::string& path) {
    const std::vector<unsigned char> b = read_bytes(path);
    switch (format_of(path, b)) {
    case Format::Png: return decode_png(path, b);
    case Format::Jpeg: return decode_jpeg(path, b);
    case Format::Pgm: return decode_pgm(path, b);
    }
    return {};
}

}  // namespace orbvp
