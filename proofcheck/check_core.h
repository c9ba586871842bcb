/* The proof checker's arithmetic and bookkeeping (docs/verify.md, "verify without trusting
 * exactgrasp"). C and GMP only; no part of the engine, the filter, the oracle or any reader.
 *
 * Every boundary wrench is the primitive integer vector ŵ positively proportional to
 * w = (f_x, f_y, p_x f_y - p_y f_x) for a cone edge f at p; w_{2c} is contact c's left edge,
 * w_{2c+1} its right edge. A line proves, with integers only:
 *   fc      grasp g: lambda_k > 0 and sum lambda_k ŵ_k = 0 over the grasp's wrenches, and the
 *           three basis wrenches are independent: the grasp is force closure;
 *   not fc  contacts c: v != 0 and v.ŵ >= 0 for both wrenches of every listed contact: no grasp
 *           of those contacts is force closure.
 * Complete mode also counts: every grasp of `arity` contacts is proved exactly one way. A cover of
 * fewer than `arity` contacts proves nothing and fails; in complete mode a cover repeating an
 * earlier one's normal or contact list fails on sight, and after a cover that fails (nothing new,
 * or a grasp also proved FC) every later cover fails on sight: only covers that each prove a new
 * grasp are ever marked (a copied or padded proof costs nothing beyond its first bad line). */
#ifndef EXACTGRASP_CHECK_CORE_H
#define EXACTGRASP_CHECK_CORE_H
#include <stddef.h>

#include <gmp.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct egc egc;

/* A checker for n contacts and grasps of `arity` (2 or 3) contacts; NULL if out of memory.
 * complete != 0: also keep, per grasp, how it was proved (one byte per grasp). */
egc *egc_new(unsigned long n, unsigned arity, int complete);
void egc_free(egc *c);

/* Each function returns NULL if the line holds, else the reason (valid until the next call). */

/* Contact i (each contact once, before any line), from six rationals q[0..5]: position (q0, q1),
 * left edge (q2, q3), right edge (q4, q5). Fails for a zero or for opposite edges. */
const char *egc_contact(egc *c, unsigned long i, mpq_srcptr q);

/* An FC line: `arity` distinct contacts g, basis positions (0 .. 2 arity - 1), 2 arity lambdas
 * in the order w_{g0 l}, w_{g0 r}, w_{g1 l}, ... In complete mode the basis must be the
 * lexicographically first independent triple and the grasp must not be proved already. */
const char *egc_fc(egc *c, const unsigned long *g, const unsigned long basis[3], mpz_srcptr lambda);

/* A not-FC line: normal v and m distinct contacts. cover == 0: the line is one grasp (m = arity).
 * cover != 0 in complete mode: v must be primitive and lie on the planes of two independent
 * wrenches of the set, the list must be every contact whose two wrenches have v.ŵ >= 0, and
 * some grasp of it must not be proved already, its normal and its list must differ from every
 * earlier cover's, and no earlier cover may have failed. A cover of m < arity fails. */
const char *egc_not_fc(egc *c, mpz_srcptr v, const unsigned long *contacts, size_t m, int cover);

/* Complete mode: a grasp of the list being compared with the proof (distinct, any order). */
const char *egc_listed(egc *c, const unsigned long *g);

/* Complete mode, after every line: NULL if every grasp is proved exactly one way (and, if any
 * grasp was listed, the list is exactly the FC set); else the first problem, naming the grasp. */
const char *egc_finish(egc *c, int have_list);

/* Counts after egc_finish: grasps of the arity, proved FC, proved not FC. */
void egc_counts(const egc *c, unsigned long long *grasps, unsigned long long *fc, unsigned long long *not_fc);

/* Complete mode: grasps the covers proved for the first time, and again. */
void egc_work(const egc *c, unsigned long long *fresh, unsigned long long *again);

/* The primitive wrench k (0 .. 2n - 1), for --echo. */
const mpz_t *egc_wrench(const egc *c, unsigned long k);

#ifdef __cplusplus
}
#endif
#endif
