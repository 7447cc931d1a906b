/* A tiny vsnprintf for the core's error messages, so that the core library
 * references no stdio (firmware builds, docs/embedding.md). It knows only
 * the conversions the messages use: %d %i %u (int), %zu (size_t), %lld
 * (long long), %s, %c, %g (6 significant digits, as printf's %g; the last
 * digit may differ from a correctly rounded printf in rare near-ties) and
 * %%; no flags, widths or precisions. Anything else is copied as it is. */
#include "ccs_internal.h"

#include <math.h>
#include <stdarg.h>
#include <string.h>

typedef struct out_buf {
    char *p;
    size_t size, len; /* len: characters produced so far (maybe truncated) */
} out_buf;

static void put(out_buf *o, char c)
{
    if (o->len + 1 < o->size) o->p[o->len] = c;
    ++o->len;
}

static void puts_(out_buf *o, const char *s)
{
    while (*s) put(o, *s++);
}

static void put_uint(out_buf *o, unsigned long long v)
{
    char d[24];
    int n = 0;
    do { d[n++] = (char)('0' + (int)(v % 10u)); v /= 10u; } while (v);
    while (n) put(o, d[--n]);
}

static void put_int(out_buf *o, long long v)
{
    if (v < 0) { put(o, '-'); put_uint(o, 0ull - (unsigned long long)v); }
    else put_uint(o, (unsigned long long)v);
}

/* %g with precision 6. The six significant digits come from one scaling
 * by an exact power of ten (a single rounding for decimal exponents within
 * 10^+-22 of the digits, stepwise beyond) and round-half-even, as printf
 * does on the exact value; fixed notation for exponents -4..5, trailing
 * zeros removed. */
static const double pow10_tab[23] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
                                     1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* a * 10^k, k any integer (a > 0 finite). */
static double scale10(double a, int k)
{
    if (k >= 0 && k <= 22) return a * pow10_tab[k];
    if (k < 0 && k >= -22) return a / pow10_tab[-k];
    /* Far from 1: steps of 10^16 first (the result only needs ~1e-15). */
    while (k > 22) { a *= 1e16; k -= 16; }
    while (k < -22) { a /= 1e16; k += 16; }
    return k >= 0 ? a * pow10_tab[k] : a / pow10_tab[-k];
}

static void put_g(out_buf *o, double x)
{
    if (isnan(x)) { puts_(o, signbit(x) ? "-nan" : "nan"); return; }
    if (signbit(x)) put(o, '-');
    double a = fabs(x);
    if (isinf(a)) { puts_(o, "inf"); return; }
    if (a == 0.0) { put(o, '0'); return; }
    /* Decimal exponent estimate, corrected below. */
    int e = 0;
    double b = a;
    while (b >= 1e16) { b /= 1e16; e += 16; }
    while (b >= 10.0) { b /= 10.0; ++e; }
    while (b < 1e-16) { b *= 1e16; e -= 16; }
    while (b < 1.0) { b *= 10.0; --e; }
    long m = 0;
    for (int tries = 0; tries < 3; ++tries) {
        double mr = scale10(a, 5 - e);
        m = (long)mr;
        double fr = mr - (double)m;
        if (fr > 0.5 || (fr == 0.5 && (m & 1))) ++m;
        if (m >= 1000000L) { ++e; continue; }
        if (m < 100000L) { --e; continue; }
        break;
    }
    if (m >= 1000000L) m = 100000L; /* exactly 10^(e+1) after rounding */
    char dig[6];
    for (int k = 5; k >= 0; --k) { dig[k] = (char)('0' + (int)(m % 10)); m /= 10; }
    int nd = 6;
    while (nd > 1 && dig[nd - 1] == '0') --nd; /* significant digits kept */
    if (e >= -4 && e < 6) {
        if (e < 0) {
            puts_(o, "0.");
            for (int k = 0; k < -e - 1; ++k) put(o, '0');
            for (int k = 0; k < nd; ++k) put(o, dig[k]);
        } else {
            for (int k = 0; k <= e; ++k) put(o, k < nd ? dig[k] : '0');
            if (nd > e + 1) {
                put(o, '.');
                for (int k = e + 1; k < nd; ++k) put(o, dig[k]);
            }
        }
    } else {
        put(o, dig[0]);
        if (nd > 1) {
            put(o, '.');
            for (int k = 1; k < nd; ++k) put(o, dig[k]);
        }
        put(o, 'e');
        put(o, e < 0 ? '-' : '+');
        if (e < 0) e = -e;
        if (e < 10) put(o, '0');
        put_uint(o, (unsigned)e);
    }
}

int ccs__vformat(char *buf, size_t size, const char *fmt, va_list ap)
{
    out_buf o = {buf, size, 0};
    for (const char *f = fmt; *f; ++f) {
        if (*f != '%') { put(&o, *f); continue; }
        const char *start = f++;
        switch (*f) {
        case 'd': case 'i': put_int(&o, va_arg(ap, int)); break;
        case 'u': put_uint(&o, va_arg(ap, unsigned)); break;
        case 'c': put(&o, (char)va_arg(ap, int)); break;
        case 's': { const char *s = va_arg(ap, const char *); puts_(&o, s ? s : "(null)"); break; }
        case 'g': put_g(&o, va_arg(ap, double)); break;
        case '%': put(&o, '%'); break;
        case 'z':
            if (f[1] == 'u') { ++f; put_uint(&o, va_arg(ap, size_t)); break; }
            goto unknown;
        case 'l':
            if (f[1] == 'l' && f[2] == 'd') { f += 2; put_int(&o, va_arg(ap, long long)); break; }
            goto unknown;
        default:
        unknown:
            /* Not a conversion this formatter knows: copy it, consume
             * nothing (the messages never get here). */
            for (const char *c = start; c <= f && *c; ++c) put(&o, *c);
            if (!*f) --f;
            break;
        }
    }
    if (size) buf[o.len < size ? o.len : size - 1] = '\0';
    return o.len > 0x7fffffff ? 0x7fffffff : (int)o.len;
}

int ccs__format(char *buf, size_t size, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = ccs__vformat(buf, size, fmt, ap);
    va_end(ap);
    return n;
}
