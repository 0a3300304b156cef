/* What the engine's per-step loops share: the vector types of GCC's
 * vector extension, the two-lane dot products that reproduce the baseline
 * build's order of a vectorised dot (the same bits in every clone), and
 * the attributes that compile a function twice on x86-64, for AVX2
 * (x86-64-v3, chosen at load time where the processor has it) and for the
 * baseline. */
#ifndef VBIX_HOT_H
#define VBIX_HOT_H

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 11
/* the step: with fused multiply-adds in the AVX2 clone (18 % fewer
 * instructions a passage), so the clones differ in the last bits */
#define SOLVER_HOT __attribute__((target_clones("arch=x86-64-v3", "default")))
/* the per-step outputs: without them, so both clones give the baseline's
 * bits where the order of the sums is the code's own */
#define HOT_SAME_BITS __attribute__((target_clones("arch=x86-64-v3", "default"), optimize("fp-contract=off")))
#else
#define SOLVER_HOT
#define HOT_SAME_BITS
#endif

/* four (two) doubles side by side, and the same at any double's address
 * (as the intrinsics' unaligned loads take them) */
typedef double v4 __attribute__((vector_size(4 * sizeof(double))));
typedef double v4u __attribute__((vector_size(4 * sizeof(double)), may_alias, aligned(sizeof(double))));
typedef double v2 __attribute__((vector_size(2 * sizeof(double))));
typedef double v2u __attribute__((vector_size(2 * sizeof(double)), may_alias, aligned(sizeof(double))));

/* g . a and g . b in one pass over np values (n padded to a multiple of 4
 * with zeros in g, a and b), in two lanes of even and odd terms added at
 * the end: the baseline build's order of a vectorised dot over n. */
static inline __attribute__((always_inline)) void dot_pair(int np, const double *g, const double *a, const double *b,
							     double out[2])
{
	v2 sa = {0.0, 0.0}, sb = {0.0, 0.0};
	for (int i = 0; i < np; i += 2) {
		const v2 gi = *(const v2u *)(g + i);
		sa += gi * *(const v2u *)(a + i);
		sb += gi * *(const v2u *)(b + i);
	}
	out[0] = sa[1] + (0.0 + sa[0]);
	out[1] = sb[1] + (0.0 + sb[0]);
}

/* g . a likewise. */
static inline __attribute__((always_inline)) double dot_lanes(int np, const double *g, const double *a)
{
	v2 s = {0.0, 0.0};
	for (int i = 0; i < np; i += 2)
		s += *(const v2u *)(g + i) * *(const v2u *)(a + i);
	return s[1] + (0.0 + s[0]);
}

#endif
