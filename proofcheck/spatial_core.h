/* The spatial proof checks (docs/spatial.md "Certificates", docs/formats.md "Spatial proofs"). C and
 * GMP only; no part of the spatial library, its filter, its LP or its readers.
 *
 * A contact is a position p, a normal n, a torsional coefficient gamma >= 0 and m >= 1 edges e_j.
 * Its generator wrenches are, for each edge in order, w = (e, p × e) (gamma = 0), or the two
 * (e, p × e + gamma (e.n / n.n) n) then (e, p × e − gamma (e.n / n.n) n) (gamma > 0); each is
 * taken as the primitive integer vector ŵ positively proportional to it. A grasp's wrenches are
 * its contacts' generators, contact after contact. A line proves, with integers only:
 *   fc      lambda_k > 0 with sum lambda_k ŵ_k = 0 over the grasp's wrenches, and the six basis
 *           wrenches (positions, ascending) have a nonzero determinant: force closure in R^6;
 *   not fc  v != 0 with v.ŵ >= 0 for every wrench of the grasp: not force closure. */
#ifndef EXACTGRASP_SPATIAL_CORE_H
#define EXACTGRASP_SPATIAL_CORE_H
#include <stddef.h>

#include <gmp.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct egs egs;

/* A checker for n contacts and grasps of `arity` (1 .. 8) contacts; NULL if out of memory. */
egs *egs_new(unsigned long n, unsigned arity);
void egs_free(egs *c);

/* Contact i (each once, before any line): q[0..2] the position, q[3..5] the normal, q[6] gamma;
 * m edges, e[3j .. 3j+2] the j-th. Fails for m = 0, a zero edge, gamma < 0, a zero normal with
 * gamma > 0, or an edge with e.n <= 0 when n != 0. NULL if it holds, else the reason. */
const char *egs_contact(egs *c, unsigned long i, mpq_srcptr q, unsigned long m, mpq_srcptr e);

/* The number of generator wrenches of contact i, and wrench k of it (six integers), for --echo. */
unsigned long egs_generators(const egs *c, unsigned long i);
const mpz_t *egs_wrench(const egs *c, unsigned long i, unsigned long k);

/* The number of wrenches of the grasp g (arity distinct contacts, any order). */
unsigned long egs_grasp_wrenches(const egs *c, const unsigned long *g);

/* An FC line: `arity` contacts g, six basis positions, one lambda per wrench of the grasp.
 * first != 0 (complete proofs): the basis must be the lexicographically first independent six. */
const char *egs_fc(egs *c, const unsigned long *g, const unsigned long basis[6], mpz_srcptr lambda, int first);

/* A not-FC line: six integers v and `arity` contacts g. */
const char *egs_not_fc(egs *c, mpz_srcptr v, const unsigned long *g);

#ifdef __cplusplus
}
#endif
#endif
