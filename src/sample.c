/* Where the samples of a pixel go: stratified jitter for any sample count.
 *
 * spp samples are laid out in q = floor(spp / m) rows, m = floor(sqrt(spp)).
 * When spp = m q every row holds m samples: an m x q grid. Otherwise
 * r = spp - m q (0 < r < m <= q) rows hold m + 1 samples and the other q - r
 * hold m, and each row is as tall as its share of the samples (count / spp),
 * its strata each 1 / count wide: every stratum then has area exactly 1/spp,
 * so a uniform jitter inside each covers the pixel evenly and the expected
 * mean offset is the pixel centre. Strata stay nearly square (sides 1/m or
 * 1/(m+1) across, m/spp or (m+1)/spp down), so no count has a stratum
 * stretched across the pixel. A full grid is computed by the grid formula
 * itself, which keeps its samples, and so its images, bit for bit. */
#include "hash_internal.h"
#include "raytrace/render.h"

/* A number in [0, 1) from 24 bits of the hash of (a, b, c). */
static rt_real random01(uint32_t a, uint32_t b, uint32_t c)
{
    uint32_t h = rti_hash32(a ^ rti_hash32(b ^ rti_hash32(c)));
    return (rt_real)(h >> 8) * (rt_real)(1.0 / 16777216.0);
}

void rt_sample_offset(int k, int spp, uint32_t pixel, uint32_t seed, rt_real *ox, rt_real *oy)
{
    int m, q, r, wide, count, row, before;
    uint32_t key = pixel * 0x9e3779b9U + (uint32_t)k;
    rt_real u, v;
    if (spp <= 1) {
        *ox = *oy = (rt_real)0.5;
        return;
    }
    m = (int)rt_real_sqrt((rt_real)spp); /* floor(sqrt(spp)), made exact below */
    while (m * m > spp)
        m--;
    while ((m + 1) * (m + 1) <= spp)
        m++;
    q = spp / m;
    r = spp - m * q;
    u = random01(key, seed, 0x51ed2701U);
    v = random01(key, seed, 0x2545f491U);
    if (r == 0) {
        row = k / m; /* the grid's row; k % m its column */
        *ox = ((rt_real)(k - row * m) + u) / (rt_real)m;
        *oy = ((rt_real)row + v) / (rt_real)q;
        return;
    }
    wide = r * (m + 1); /* samples in the rows of m + 1 */
    if (k < wide) {
        count = m + 1;
        row = k / count;
        before = row * count;
    } else {
        count = m;
        row = r + (k - wide) / m;
        before = wide + (row - r) * m;
    }
    *ox = ((rt_real)(k - before) + u) / (rt_real)count;
    *oy = ((rt_real)before + v * (rt_real)count) / (rt_real)spp;
}
