/* Functions of the per-step outputs compiled twice on x86-64, for AVX2
 * (x86-64-v3, chosen at load time where the processor has it) and for the
 * baseline, as the solver's step (solver_sys.h, SOLVER_HOT), but without
 * fused multiply-adds: both give the baseline's bits where the order of
 * the sums is the code's own (element-wise loops, copies). */
#ifndef VBIX_HOT_H
#define VBIX_HOT_H

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 11
#define HOT_SAME_BITS __attribute__((target_clones("arch=x86-64-v3", "default"), optimize("fp-contract=off")))
#else
#define HOT_SAME_BITS
#endif

#endif
