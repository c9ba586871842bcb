/* Quality certificates (docs/quality.md "Certificates", docs/formats.md "Quality certificates"):
 * the checker of a grasp's Ferrari–Canny eps², C and GMP only, shared by exactgrasp-check and
 * `exactgrasp check --quality`.
 *
 * The wrench points are computed here, from the contacts and the parameters the user gives (never
 * from the certificate): L1 the 2m normalised boundary wrenches (s e_x, s e_y, s (p - c) x e / rho)
 * of the grasp's m contacts (w_{g0 l}, w_{g0 r}, w_{g1 l}, ...), Linf the 3^m sums with one summand
 * 0, w_l or w_r per contact (point k: k's base-3 digits, the first contact's the most significant,
 * 0 = zero, 1 = left, 2 = right). Only rational wrenches: a square root that is irrational makes
 * the line unusable (EGQ_UNUSABLE, naming the contact).
 *
 * A line `e g.. E U0 U1 U2 H F a0 b0 c0 ..` proves eps² = E by
 *   the upper bound  U·w <= H for every point, H >= 0, U != 0: eps² <= H²/|U|² <= E;
 *   the lower bound  F triangles of point indices, each non-degenerate, its plane N·x = h (N = (b-a)x(c-a))
 *                    supporting (every point has N·w <= h) with h > 0 and h²/|N|² >= E, and every
 *                    directed edge once, its reverse once: a closed outward surface on the hull's
 *                    boundary, so the whole boundary is at distance² >= E (none needed for E = 0);
 * and then the user's claim on eps² (= Q, >= Q or <= Q) must follow from E. */
#ifndef EXACTGRASP_QUALITY_CORE_H
#define EXACTGRASP_QUALITY_CORE_H
#include <stddef.h>

#include <gmp.h>

#ifdef __cplusplus
extern "C" {
#endif

enum { EGQ_L1 = 0, EGQ_LINF = 1 };                         /* the metric */
enum { EGQ_NONE = 0, EGQ_NORMAL = 1, EGQ_EDGE = 2 };       /* the force normalisation */
enum { EGQ_EQUAL = 0, EGQ_AT_LEAST = 1, EGQ_AT_MOST = 2 };  /* the claim on eps² */
enum { EGQ_HOLDS = 0, EGQ_FAILS = 1, EGQ_MALFORMED = 2, EGQ_UNUSABLE = 3 }; /* a line's verdict */

typedef struct egq egq;

/* A checker for grasps of `arity` (1 to 3) of n contacts. center = (cx, cy); rho > 0 the torque
 * scale unless max_radius (then rho = the largest |p - c| over the contacts, after egq_ready). The
 * claim: eps² `claim` (EGQ_EQUAL, ...) `value`. NULL if out of memory or out of range. */
egq *egq_new(unsigned long n, unsigned arity, int metric, int normalise, mpq_srcptr cx, mpq_srcptr cy,
             mpq_srcptr rho, int max_radius, int claim, mpq_srcptr value);
void egq_free(egq *q);

/* Contact i from six rationals (x y lx ly rx ry). Never fails: a contact whose normalised edges are
 * irrational is recorded and refused when a line uses it. */
void egq_contact(egq *q, unsigned long i, mpq_srcptr c6);

/* After every contact: NULL, or why the parameters cannot be used (max-radius irrational). */
const char *egq_ready(egq *q);

/* The header the parameters give, "q ARITY N METRIC CX CY RHO NORM" (malloc'd; free it). */
char *egq_header(const egq *q);

/* The claim in words, "L1 eps² >= 1/9 (center (0, 0), torque scale 1, normalise normal)" (malloc'd). */
char *egq_claim_text(const egq *q);

/* One line's fields after "e " (modified in place; single spaces, canonical numbers). Returns
 * EGQ_HOLDS, or EGQ_FAILS / EGQ_MALFORMED / EGQ_UNUSABLE with *why (valid until the next call). */
int egq_line(egq *q, char *fields, const char **why);

#ifdef __cplusplus
}
#endif
#endif
