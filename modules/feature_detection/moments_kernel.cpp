#include "modules/feature_detection/moments_kernel.hpp"
#include "modules/common/simd_clones.hpp"

namespace orbvp {

Moments disc_moments(const GrayImage& img, int x, int y) { return disc_moments(img.row(y) + x, img.width); }

ORBVP_SIMD_CLONES
Moments disc_moments(const std::uint8_t* c, int stride) {
    std::int32_t m10 = 0, m01 = 0;
    for (int u = -kPatchRadius; u <= kPatchRadius; ++u) m10 += u * c[u];
    for (int v = 1; v <= kPatchRadius; ++v) {
        const int r = kDiscHalfWidth[v];
        std::int32_t vsum = 0;
        for (int u = -r; u <= r; ++u) {
            const int below = c[u + v * stride], above = c[u - v * stride];
            vsum += below - above;
            m10 += u * (below + above);
        }
        m01 += v * vsum;
    }
    return {m10, m01};
}

int disc_pixel_count() {
    int n = 2 * kPatchRadius + 1;
    for (int v = 1; v <= kPatchRadius; ++v) n += 2 * (2 * kDiscHalfWidth[v] + 1);
    return n;
}

}  // namespace orbvp
