/* The zlib stream of deflate_internal.h.
 *
 * Input collects in a window of two 32 KiB halves. When it is full, LZ77
 * runs over it up to MIN_LOOKAHEAD bytes before its end (so every match can
 * reach its longest), the block so far is coded, and the upper half moves
 * down, the hash chains with it. Each position is kept in a chain of the
 * earlier positions with the same hash of their first three bytes; a
 * search follows it at most MAX_CHAIN links (a quarter once a good match is
 * in hand) and stops at a NICE_LENGTH match. Lazy matching: a match shorter
 * than MAX_LAZY is kept only if the next position starts no longer one
 * (the parameters of zlib's default level).
 *
 * A block ends when its symbol buffer is full, before the window moves and
 * at the end; so its input is still in the window, at most 64 KiB, and a
 * stored block can copy it. Its cost is counted exactly for the three
 * codings and the smallest is written; Huffman codes are limited to 15 bits
 * (7 for the code-length code) by moving leaves up the tree. */
#include <stdbool.h>
#include <string.h>
#include "alloc_internal.h"
#include "deflate_internal.h"

#define WSIZE 32768 /* the window's reach, and each half */
#define WMASK (WSIZE - 1)
#define WIN_BYTES (2L * WSIZE) /* the window's two halves */
#define MIN_MATCH 3
#define MAX_MATCH 258
#define MIN_LOOKAHEAD (MAX_MATCH + MIN_MATCH + 1)
/* Farthest match distance: a chain link of a position this far back has
 * not been overwritten by a newer position in its slot. */
#define MAX_DIST (WSIZE - MIN_LOOKAHEAD)
#define HASH_BITS 15
#define HASH_SIZE (1 << HASH_BITS)
#define MAX_CHAIN 128
#define GOOD_LENGTH 8
#define NICE_LENGTH 128
#define MAX_LAZY 16
#define TOO_FAR 4096 /* a 3-byte match this far costs more than its literals */
#define SYM_MAX 16384
#define NIL (-1)

#define LITLEN_CODES 286 /* 256 literals, end of block, 29 length codes */
#define DIST_CODES 30
#define CODELEN_CODES 19
#define END_BLOCK 256
#define MAX_BITS 15
#define MAX_CODELEN_BITS 7
/* One header's code lengths, run-length coded: at most one item each. */
#define LENGTHS_MAX (LITLEN_CODES + DIST_CODES)

/* RFC 1951 3.2.5: the first length (distance) of each code and its extra
 * bits. */
static const uint16_t length_base[29] = { 3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                          31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258 };
static const unsigned char length_extra[29] = { 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                                2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0 };
static const uint16_t dist_base[30] = { 1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,    49,    65,    97,    129,
                                        193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577 };
static const unsigned char dist_extra[30] = { 0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                              6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13 };
/* RFC 1951 3.2.7: the order in which code-length code lengths are sent. */
static const unsigned char codelen_order[CODELEN_CODES] = { 16, 17, 18, 0, 8, 7, 9, 6, 10, 5,
                                                            11, 4,  12, 3, 13, 2, 14, 1, 15 };

/* A prefix code: each symbol's length in bits (0: unused) and its code,
 * bit-reversed, as deflate sends it (first bit in the lowest). */
typedef struct code {
    unsigned char len[LITLEN_CODES + 2];
    uint16_t bits[LITLEN_CODES + 2];
} code;

struct rti_deflate {
    rt_allocator alloc;
    rti_deflate_sink sink;
    void *ud;
    rt_status status; /* the first failure, returned from then on */
    uint32_t adler;
    /* positions index win; pos is the next byte to code, end the end of
     * the input, ins the next position to enter the hash chains, and
     * block_start the first byte of the block being collected */
    long pos, end, ins, block_start;
    long lazy_pos; /* the position whose match lazy matching found, or NIL */
    int lazy_len, lazy_dist;
    /* the block's symbols: a literal (dist 0) or a match */
    size_t nsym;
    uint16_t sym_len[SYM_MAX]; /* the literal, or the match's length */
    uint16_t sym_dist[SYM_MAX];
    uint32_t bitbuf; /* bits not yet a whole byte, the first in bit 0 */
    int bitcount;
    size_t out_len;
    unsigned char length_code[MAX_MATCH + 1 - MIN_MATCH]; /* length - 3 -> code - 257 */
    unsigned char dist_code[512]; /* distance - 1 below 256, else 256 + (d - 1) / 128 */
    code fixed_litlen, fixed_dist;
    int32_t head[HASH_SIZE]; /* the latest position of each hash, or NIL */
    int32_t prev[WSIZE];     /* the previous position with the same hash */
    unsigned char win[WIN_BYTES];
    unsigned char out[RTI_DEFLATE_OUT];
};

uint32_t rti_adler32(uint32_t adler, const unsigned char *p, size_t n)
{
    uint32_t a = adler & 0xffff, b = adler >> 16;
    while (n > 0) {
        /* 5552 bytes are the most whose sums fit 32 bits before the modulo */
        size_t k = n < 5552 ? n : 5552;
        n -= k;
        while (k--) {
            a += *p++;
            b += a;
        }
        a %= 65521;
        b %= 65521;
    }
    return b << 16 | a;
}

/* ---- output ---- */

static void out_flush(rti_deflate *z)
{
    if (z->out_len > 0 && z->status == RT_OK)
        z->status = z->sink(z->ud, z->out, z->out_len);
    z->out_len = 0;
}

static void byte_put(rti_deflate *z, unsigned char c)
{
    z->out[z->out_len++] = c;
    if (z->out_len == sizeof z->out)
        out_flush(z);
}

/* The n (at most 16) low bits of v, first the lowest. */
static void bits_put(rti_deflate *z, uint32_t v, int n)
{
    z->bitbuf |= v << z->bitcount;
    z->bitcount += n;
    while (z->bitcount >= 8) {
        byte_put(z, (unsigned char)(z->bitbuf & 0xff));
        z->bitbuf >>= 8;
        z->bitcount -= 8;
    }
}

/* Pads to a byte boundary with zero bits. */
static void bits_align(rti_deflate *z)
{
    if (z->bitcount > 0)
        bits_put(z, 0, 8 - z->bitcount);
}

/* ---- Huffman codes ---- */

/* Code lengths of at most `limit` bits for the n symbols of frequencies
 * freq (0: unused), minimising the coded size. Huffman's tree is built by
 * the two-queue method over the used symbols sorted by frequency; where it
 * is deeper than the limit, the pair of deepest leaves loses one to the
 * level above, and the other becomes, with a leaf from the deepest level
 * above that has one, a pair one level lower: the lengths still fill the
 * code space exactly. The lengths are then dealt out, longest to the least
 * frequent. Fewer than two used symbols get two one-bit codes (a complete
 * code, which every decoder takes). */
static void huffman_lengths(const uint32_t *freq, int n, int limit, unsigned char *len)
{
    int sym[LITLEN_CODES], parent[2 * LITLEN_CODES], depth[2 * LITLEN_CODES], count[2 * LITLEN_CODES];
    uint32_t w[2 * LITLEN_CODES];
    int m = 0, i, j, k, d, maxd = 0;
    for (i = 0; i < n; i++) {
        len[i] = 0;
        if (freq[i] == 0)
            continue;
        /* insertion by (frequency, symbol): at most 286 symbols */
        for (j = m++; j > 0 && freq[sym[j - 1]] > freq[i]; j--)
            sym[j] = sym[j - 1];
        sym[j] = i;
    }
    if (m < 2) {
        /* the one used (or symbol 0) and a partner */
        int one = m == 1 ? sym[0] : 0;
        len[one] = 1;
        len[one == 0 ? 1 : 0] = 1;
        return;
    }
    for (i = 0; i < m; i++)
        w[i] = freq[sym[i]];
    /* leaves 0 .. m-1, internal nodes m .. 2m-2 in the order made */
    for (i = 0, j = m, k = m; k < 2 * m - 1; k++) {
        int pick, two;
        for (two = 0; two < 2; two++) {
            pick = i < m && (j >= k || w[i] <= w[j]) ? i++ : j++;
            parent[pick] = k;
            w[k] = two ? w[k] + w[pick] : w[pick];
        }
    }
    depth[2 * m - 2] = 0;
    for (k = 2 * m - 3; k >= 0; k--)
        depth[k] = depth[parent[k]] + 1;
    memset(count, 0, sizeof count);
    for (i = 0; i < m; i++) {
        count[depth[i]]++;
        maxd = depth[i] > maxd ? depth[i] : maxd;
    }
    for (d = maxd; d > limit; d--)
        while (count[d] > 0) {
            for (j = d - 2; count[j] == 0; j--)
                ;
            count[d] -= 2;
            count[d - 1] += 1;
            count[j + 1] += 2;
            count[j] -= 1;
        }
    for (i = 0, d = maxd < limit ? maxd : limit; d >= 1; d--)
        for (k = 0; k < count[d]; k++)
            len[sym[i++]] = (unsigned char)d;
}

/* The canonical codes (RFC 1951 3.2.2) of n symbols of lengths c->len. */
static void huffman_codes(code *c, int n)
{
    int count[MAX_BITS + 1], next[MAX_BITS + 1], i, b, v = 0;
    memset(count, 0, sizeof count);
    for (i = 0; i < n; i++)
        count[c->len[i]]++;
    count[0] = 0;
    for (b = 1; b <= MAX_BITS; b++) {
        v = (v + count[b - 1]) << 1;
        next[b] = v;
    }
    for (i = 0; i < n; i++) {
        int l = c->len[i], x = l ? next[l]++ : 0, r = 0;
        for (b = 0; b < l; b++)
            r |= ((x >> b) & 1) << (l - 1 - b);
        c->bits[i] = (uint16_t)r;
    }
}

static void code_put(rti_deflate *z, const code *c, int sym)
{
    bits_put(z, c->bits[sym], c->len[sym]);
}

/* ---- blocks ---- */

static int dist_code_of(const rti_deflate *z, int dist)
{
    return dist <= 256 ? z->dist_code[dist - 1] : z->dist_code[256 + ((dist - 1) >> 7)];
}

/* The block's symbol counts. */
static void block_count(const rti_deflate *z, uint32_t *lf, uint32_t *df)
{
    size_t i;
    memset(lf, 0, LITLEN_CODES * sizeof *lf);
    memset(df, 0, DIST_CODES * sizeof *df);
    for (i = 0; i < z->nsym; i++) {
        if (z->sym_dist[i] == 0) {
            lf[z->sym_len[i]]++;
        } else {
            lf[257 + z->length_code[z->sym_len[i] - MIN_MATCH]]++;
            df[dist_code_of(z, z->sym_dist[i])]++;
        }
    }
    lf[END_BLOCK] = 1;
}

/* Bits of the block's symbols (end of block included) under two codes. */
static unsigned long data_bits(const uint32_t *lf, const uint32_t *df, const code *lc, const code *dc)
{
    unsigned long bits = 0;
    int i;
    for (i = 0; i < LITLEN_CODES; i++)
        bits += lf[i] * (unsigned long)(lc->len[i] + (i > END_BLOCK ? length_extra[i - 257] : 0));
    for (i = 0; i < DIST_CODES; i++)
        bits += df[i] * (unsigned long)(dc->len[i] + dist_extra[i]);
    return bits;
}

/* A dynamic block's header: its code lengths run-length coded (16: the
 * last length 3-6 times more, 17: 3-10 zeros, 18: 11-138 zeros) and the
 * code of those symbols. */
typedef struct header {
    int hlit, hdist, hclen, n;
    unsigned char sym[LENGTHS_MAX], extra[LENGTHS_MAX];
    code cl;
} header;

static void header_item(header *h, uint32_t *cf, int sym, int extra)
{
    h->sym[h->n] = (unsigned char)sym;
    h->extra[h->n++] = (unsigned char)extra;
    cf[sym]++;
}

/* Fills h for the codes lc and dc; returns its size in bits. */
static unsigned long header_make(header *h, const code *lc, const code *dc)
{
    unsigned char lens[LENGTHS_MAX];
    uint32_t cf[CODELEN_CODES];
    unsigned long bits;
    int i, total;
    for (h->hlit = LITLEN_CODES; h->hlit > 257 && lc->len[h->hlit - 1] == 0; h->hlit--)
        ;
    for (h->hdist = DIST_CODES; h->hdist > 1 && dc->len[h->hdist - 1] == 0; h->hdist--)
        ;
    total = h->hlit + h->hdist;
    memcpy(lens, lc->len, (size_t)h->hlit);
    memcpy(lens + h->hlit, dc->len, (size_t)h->hdist);
    memset(cf, 0, sizeof cf);
    h->n = 0;
    for (i = 0; i < total;) {
        int l = lens[i], run = 1, r;
        while (i + run < total && lens[i + run] == l)
            run++;
        i += run;
        if (l == 0) {
            for (; run >= 11; run -= r)
                header_item(h, cf, 18, (r = run < 138 ? run : 138) - 11);
            if (run >= 3) {
                header_item(h, cf, 17, run - 3);
                run = 0;
            }
        } else {
            header_item(h, cf, l, 0);
            for (run--; run >= 3; run -= r)
                header_item(h, cf, 16, (r = run < 6 ? run : 6) - 3);
        }
        for (; run > 0; run--)
            header_item(h, cf, l, 0);
    }
    huffman_lengths(cf, CODELEN_CODES, MAX_CODELEN_BITS, h->cl.len);
    huffman_codes(&h->cl, CODELEN_CODES);
    for (h->hclen = CODELEN_CODES; h->hclen > 4 && h->cl.len[codelen_order[h->hclen - 1]] == 0; h->hclen--)
        ;
    bits = 5 + 5 + 4 + 3 * (unsigned long)h->hclen;
    for (i = 0; i < CODELEN_CODES; i++)
        bits += cf[i] * (unsigned long)(h->cl.len[i] + (i == 16 ? 2 : i == 17 ? 3 : i == 18 ? 7 : 0));
    return bits;
}

static void header_put(rti_deflate *z, const header *h)
{
    static const unsigned char extra_bits[3] = { 2, 3, 7 };
    int i;
    bits_put(z, (uint32_t)(h->hlit - 257), 5);
    bits_put(z, (uint32_t)(h->hdist - 1), 5);
    bits_put(z, (uint32_t)(h->hclen - 4), 4);
    for (i = 0; i < h->hclen; i++)
        bits_put(z, h->cl.len[codelen_order[i]], 3);
    for (i = 0; i < h->n; i++) {
        code_put(z, &h->cl, h->sym[i]);
        if (h->sym[i] >= 16)
            bits_put(z, h->extra[i], extra_bits[h->sym[i] - 16]);
    }
}

static void symbols_put(rti_deflate *z, const code *lc, const code *dc)
{
    size_t i;
    for (i = 0; i < z->nsym; i++) {
        int len = z->sym_len[i], dist = z->sym_dist[i], c, d;
        if (dist == 0) {
            code_put(z, lc, len);
            continue;
        }
        c = z->length_code[len - MIN_MATCH];
        code_put(z, lc, 257 + c);
        bits_put(z, (uint32_t)(len - length_base[c]), length_extra[c]);
        d = dist_code_of(z, dist);
        code_put(z, dc, d);
        bits_put(z, (uint32_t)(dist - dist_base[d]), dist_extra[d]);
    }
    code_put(z, lc, END_BLOCK);
}

/* Stored blocks of at most 65535 bytes each: their size in bits from the
 * current bit position, or the blocks themselves. */
static unsigned long stored_bits(const rti_deflate *z, long n)
{
    unsigned long bits = 0;
    int at = z->bitcount;
    do {
        long k = n < 65535 ? n : 65535;
        bits += 3 + (unsigned long)((8 - (at + 3) % 8) % 8) + 32 + 8 * (unsigned long)k;
        at = 0;
        n -= k;
    } while (n > 0);
    return bits;
}

static void stored_put(rti_deflate *z, const unsigned char *p, long n, bool last)
{
    do {
        long k = n < 65535 ? n : 65535, i;
        unsigned len = (unsigned)k, nlen = 0xffffu - len;
        n -= k;
        bits_put(z, last && n == 0, 1);
        bits_put(z, 0, 2);
        bits_align(z);
        byte_put(z, (unsigned char)(len & 0xff));
        byte_put(z, (unsigned char)(len >> 8));
        byte_put(z, (unsigned char)(nlen & 0xff));
        byte_put(z, (unsigned char)(nlen >> 8));
        for (i = 0; i < k; i++)
            byte_put(z, p[i]);
        p += k;
    } while (n > 0);
}

/* Codes the symbols collected since block_start as the smallest of the
 * three kinds of block. */
static void block_emit(rti_deflate *z, bool last)
{
    uint32_t lf[LITLEN_CODES], df[DIST_CODES];
    code lc, dc;
    header h;
    unsigned long dynamic, fixed, stored;
    long raw = z->pos - z->block_start;
    memset(&lc, 0, sizeof lc);
    memset(&dc, 0, sizeof dc);
    block_count(z, lf, df);
    huffman_lengths(lf, LITLEN_CODES, MAX_BITS, lc.len);
    huffman_codes(&lc, LITLEN_CODES);
    huffman_lengths(df, DIST_CODES, MAX_BITS, dc.len);
    huffman_codes(&dc, DIST_CODES);
    dynamic = 3 + header_make(&h, &lc, &dc) + data_bits(lf, df, &lc, &dc);
    fixed = 3 + data_bits(lf, df, &z->fixed_litlen, &z->fixed_dist);
    stored = stored_bits(z, raw);
    if (stored < fixed && stored < dynamic) {
        stored_put(z, z->win + z->block_start, raw, last);
    } else if (fixed <= dynamic) {
        bits_put(z, last, 1);
        bits_put(z, 1, 2);
        symbols_put(z, &z->fixed_litlen, &z->fixed_dist);
    } else {
        bits_put(z, last, 1);
        bits_put(z, 2, 2);
        header_put(z, &h);
        symbols_put(z, &lc, &dc);
    }
    z->nsym = 0;
    z->block_start = z->pos;
}

/* ---- LZ77 ---- */

static uint32_t hash_of(const unsigned char *s)
{
    uint32_t v = (uint32_t)s[0] | (uint32_t)s[1] << 8 | (uint32_t)s[2] << 16;
    return (uint32_t)(v * 2654435761u) >> (32 - HASH_BITS);
}

/* Enters positions up to p (each with three bytes after it) in the chains. */
static void hash_insert_to(rti_deflate *z, long p)
{
    for (; z->ins <= p && z->ins + MIN_MATCH <= z->end; z->ins++) {
        uint32_t h = hash_of(z->win + z->ins);
        z->prev[z->ins & WMASK] = z->head[h];
        z->head[h] = (int32_t)z->ins;
    }
}

/* The longest match for p longer than `longer` (0 if none) and its
 * distance; p is in the chains. */
static int match_find(const rti_deflate *z, long p, int longer, int *dist)
{
    const unsigned char *s = z->win + p;
    long lim = p - MAX_DIST, cand = z->prev[p & WMASK];
    int maxlen = z->end - p < MAX_MATCH ? (int)(z->end - p) : MAX_MATCH;
    int best = longer < MIN_MATCH - 1 ? MIN_MATCH - 1 : longer, chain = MAX_CHAIN, found = 0;
    int nice = maxlen < NICE_LENGTH ? maxlen : NICE_LENGTH;
    if (longer >= GOOD_LENGTH)
        chain >>= 2;
    if (best >= maxlen)
        return 0;
    for (; cand >= 0 && cand >= lim && chain-- > 0; cand = z->prev[cand & WMASK]) {
        const unsigned char *c = z->win + cand;
        int n = 0;
        if (c[best] != s[best] || c[0] != s[0] || c[1] != s[1])
            continue;
        while (n < maxlen && c[n] == s[n])
            n++;
        if (n > best) {
            best = found = n;
            *dist = (int)(p - cand);
            if (n >= nice)
                break;
        }
    }
    return found;
}

static void sym_add(rti_deflate *z, int len, int dist)
{
    z->sym_len[z->nsym] = (uint16_t)len;
    z->sym_dist[z->nsym++] = (uint16_t)dist;
    if (z->nsym == SYM_MAX)
        block_emit(z, false);
}

/* Codes the input up to MIN_LOOKAHEAD bytes before its end, or all of it. */
static void lz77(rti_deflate *z, bool all)
{
    long limit = all ? z->end : z->end - MIN_LOOKAHEAD;
    while (z->pos < limit && z->status == RT_OK) {
        long p = z->pos;
        int len = 0, dist = 0;
        if (z->end - p >= MIN_MATCH) {
            hash_insert_to(z, p);
            if (z->lazy_pos == p) {
                len = z->lazy_len;
                dist = z->lazy_dist;
            } else {
                len = match_find(z, p, 0, &dist);
            }
            if (len == MIN_MATCH && dist > TOO_FAR)
                len = 0;
            if (len >= MIN_MATCH && len < MAX_LAZY && z->end - (p + 1) >= MIN_MATCH) {
                int d1 = 0, l1;
                hash_insert_to(z, p + 1);
                if ((l1 = match_find(z, p + 1, len, &d1)) > len) {
                    z->lazy_pos = p + 1;
                    z->lazy_len = l1;
                    z->lazy_dist = d1;
                    len = 0;
                }
            }
        }
        /* pos first: a full symbol buffer ends the block at pos */
        if (len >= MIN_MATCH) {
            z->pos += len;
            sym_add(z, len, dist);
        } else {
            z->pos++;
            sym_add(z, z->win[p], 0);
        }
    }
}

/* Codes the full window's lower half, ends the block and moves the upper
 * half down. */
static void window_slide(rti_deflate *z)
{
    int i;
    lz77(z, false);
    if (z->status != RT_OK)
        return;
    if (z->pos > z->block_start)
        block_emit(z, false);
    memmove(z->win, z->win + WSIZE, WSIZE);
    z->pos -= WSIZE;
    z->end -= WSIZE;
    z->ins -= WSIZE;
    z->block_start -= WSIZE;
    z->lazy_pos = z->lazy_pos >= WSIZE ? z->lazy_pos - WSIZE : NIL;
    for (i = 0; i < HASH_SIZE; i++)
        z->head[i] = z->head[i] >= WSIZE ? z->head[i] - WSIZE : NIL;
    for (i = 0; i < WSIZE; i++)
        z->prev[i] = z->prev[i] >= WSIZE ? z->prev[i] - WSIZE : NIL;
}

/* ---- the stream ---- */

/* The length and distance codes' lookups, and the fixed codes (RFC 1951
 * 3.2.6). */
static void tables_init(rti_deflate *z)
{
    int c, v;
    /* each value's code: the last whose first value it reaches */
    for (c = 0, v = MIN_MATCH; v <= MAX_MATCH; v++) {
        while (c < 28 && v >= length_base[c + 1])
            c++;
        z->length_code[v - MIN_MATCH] = (unsigned char)c;
    }
    for (c = 0, v = 1; v <= WSIZE; v++) {
        while (c < DIST_CODES - 1 && v >= dist_base[c + 1])
            c++;
        if (v <= 256)
            z->dist_code[v - 1] = (unsigned char)c;
        else
            z->dist_code[256 + ((v - 1) >> 7)] = (unsigned char)c;
    }
    for (v = 0; v < LITLEN_CODES + 2; v++)
        z->fixed_litlen.len[v] = (unsigned char)(v < 144 ? 8 : v < 256 ? 9 : v < 280 ? 7 : 8);
    huffman_codes(&z->fixed_litlen, LITLEN_CODES + 2);
    for (v = 0; v < DIST_CODES; v++)
        z->fixed_dist.len[v] = 5;
    huffman_codes(&z->fixed_dist, DIST_CODES);
}

rt_status rti_deflate_open(rti_deflate **out, const rt_allocator *alloc, rti_deflate_sink sink, void *ud)
{
    rt_allocator a = rti_allocator_resolve(alloc);
    rti_deflate *z = rti_mem_alloc(&a, sizeof *z);
    int i;
    *out = NULL;
    if (!z)
        return RT_ERR_NO_MEMORY;
    memset(z, 0, offsetof(rti_deflate, head));
    z->alloc = a;
    z->sink = sink;
    z->ud = ud;
    z->status = RT_OK;
    z->adler = 1;
    z->lazy_pos = NIL;
    for (i = 0; i < HASH_SIZE; i++)
        z->head[i] = NIL;
    for (i = 0; i < WSIZE; i++)
        z->prev[i] = NIL;
    tables_init(z);
    /* CMF: deflate with a 32 KiB window; FLG: the default level, and the
     * check bits that make CMF * 256 + FLG a multiple of 31 */
    byte_put(z, 0x78);
    byte_put(z, 0x9c);
    *out = z;
    return RT_OK;
}

rt_status rti_deflate_write(rti_deflate *z, const unsigned char *data, size_t n)
{
    z->adler = rti_adler32(z->adler, data, n);
    while (n > 0 && z->status == RT_OK) {
        size_t k;
        if (z->end == WIN_BYTES)
            window_slide(z);
        k = (size_t)(WIN_BYTES - z->end);
        k = n < k ? n : k;
        memcpy(z->win + z->end, data, k);
        z->end += (long)k;
        data += k;
        n -= k;
    }
    return z->status;
}

rt_status rti_deflate_finish(rti_deflate *z)
{
    int i;
    lz77(z, true);
    if (z->status != RT_OK)
        return z->status;
    block_emit(z, true);
    bits_align(z);
    for (i = 24; i >= 0; i -= 8)
        byte_put(z, (unsigned char)((z->adler >> i) & 0xff));
    out_flush(z);
    return z->status;
}

void rti_deflate_close(rti_deflate *z)
{
    if (z) {
        rt_allocator a = z->alloc;
        rti_mem_free(&a, z, sizeof *z);
    }
}
