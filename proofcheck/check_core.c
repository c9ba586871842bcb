/* The proof checker's arithmetic and bookkeeping: see check_core.h. */
#include "check_core.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { FC = 1, NOT_FC = 2, COVERED = 4, LISTED = 8 }; /* how a grasp is proved (complete mode) */

struct egc {
  unsigned long n;
  unsigned arity;
  int complete;
  mpz_t (*w)[3];       /* the 2n primitive wrenches */
  unsigned char *mark; /* complete mode: flags per grasp, by rank */
  unsigned long long grasps, fc, not_fc;
  /* Complete mode: what the covers cost. A cover repeating an earlier cover's normal or contact
   * list is refused on sight (open-addressing tables of indices into `seen` and `lists`), and once
   * a cover fails (nothing new, or a grasp also proved FC) every later cover is refused on sight,
   * so no cover is marked that proves nothing: the marking work is the sum of C(m, arity) over
   * covers each of which proves a grasp no earlier line did. fresh / again count the grasps the
   * covers proved for the first time and again. */
  mpz_t (*seen)[3];
  size_t seen_n, *slot, slots;              /* slot[k]: 0 empty, else index + 1 into seen */
  unsigned long *lists;                     /* every cover's m and contacts, one after another */
  size_t lists_n, lists_cap, *lslot, lslots; /* lslot[k]: 0 empty, else offset + 1 into lists */
  int stopped;                              /* a cover failed: later ones are refused unmarked */
  unsigned long long fresh, again;
  mpz_t s[3], t, u; /* scratch */
  char msg[200];
};

static unsigned long long choose(unsigned long long n, unsigned k) {
  unsigned long long c = 1;
  for (unsigned s = 0; s < k; ++s) c = n < k ? 0 : c * (n - s) / (s + 1);
  return c;
}

/* Sorts a grasp of at most 3 indices into out; 0 if an index repeats or is out of range. */
static int sorted(const egc *c, const unsigned long *g, unsigned long *out) {
  for (unsigned a = 0; a < c->arity; ++a) {
    unsigned long x = g[a];
    unsigned b = a;
    if (x >= c->n) return 0;
    for (; b > 0 && out[b - 1] > x; --b) out[b] = out[b - 1];
    if (b > 0 && out[b - 1] == x) return 0;
    out[b] = x;
  }
  return 1;
}

/* The rank of an ascending grasp: C(g0, 1) + C(g1, 2) (+ C(g2, 3)). */
static unsigned long long rank_of(const egc *c, const unsigned long *g) {
  unsigned long long r = 0;
  for (unsigned a = 0; a < c->arity; ++a) r += choose(g[a], a + 1);
  return r;
}

egc *egc_new(unsigned long n, unsigned arity, int complete) {
  egc *c = calloc(1, sizeof *c);
  if (!c || (arity != 2 && arity != 3) || n > (1ul << 20)) return free(c), NULL;
  c->n = n, c->arity = arity, c->complete = complete, c->grasps = choose(n, arity);
  c->w = malloc((2 * n + 1) * sizeof *c->w);
  c->mark = complete ? calloc(c->grasps + 1, 1) : NULL;
  if (!c->w || (complete && !c->mark)) return free(c->w), free(c->mark), free(c), NULL;
  for (unsigned long k = 0; k < 2 * n; ++k) mpz_inits(c->w[k][0], c->w[k][1], c->w[k][2], NULL);
  mpz_inits(c->s[0], c->s[1], c->s[2], c->t, c->u, NULL);
  return c;
}

void egc_free(egc *c) {
  if (!c) return;
  for (unsigned long k = 0; k < 2 * c->n; ++k) mpz_clears(c->w[k][0], c->w[k][1], c->w[k][2], NULL);
  mpz_clears(c->s[0], c->s[1], c->s[2], c->t, c->u, NULL);
  for (size_t k = 0; k < c->seen_n; ++k) mpz_clears(c->seen[k][0], c->seen[k][1], c->seen[k][2], NULL);
  free(c->seen), free(c->slot), free(c->lists), free(c->lslot), free(c->w), free(c->mark), free(c);
}

const mpz_t *egc_wrench(const egc *c, unsigned long k) { return (const mpz_t *)c->w[k]; }

static const char *say(egc *c, const char *what, unsigned long a, unsigned long b) {
  snprintf(c->msg, sizeof c->msg, what, a, b);
  return c->msg;
}

const char *egc_contact(egc *c, unsigned long i, mpq_srcptr q) {
  mpq_t t, u;
  if (i >= c->n) return say(c, "contact %lu is out of range", i, 0);
  if (!mpq_sgn((q + 2)) && !mpq_sgn((q + 3))) return say(c, "contact %lu: the left edge is zero", i, 0);
  if (!mpq_sgn((q + 4)) && !mpq_sgn((q + 5))) return say(c, "contact %lu: the right edge is zero", i, 0);
  mpq_inits(t, u, NULL);
  mpq_mul(t, (q + 2), (q + 5)), mpq_mul(u, (q + 3), (q + 4)); /* left x right */
  int parallel = mpq_equal(t, u);
  mpq_mul(t, (q + 2), (q + 4)), mpq_mul(u, (q + 3), (q + 5)), mpq_add(t, t, u); /* left . right */
  int opposite = parallel && mpq_sgn(t) < 0;
  for (int e = 0; e < 2 && !opposite; ++e) {
    mpq_srcptr fx = (q + 2 + 2 * e), fy = (q + 3 + 2 * e);
    mpz_t *w = c->w[2 * i + e];
    mpq_mul(t, (q + 0), fy), mpq_mul(u, (q + 1), fx), mpq_sub(t, t, u); /* torque p x f */
    mpq_srcptr x[3] = {fx, fy, t};
    mpz_set_ui(c->u, 1); /* lcm of the denominators, then the gcd of the integers */
    for (int k = 0; k < 3; ++k) mpz_lcm(c->u, c->u, mpq_denref(x[k]));
    for (int k = 0; k < 3; ++k) mpz_divexact(w[k], c->u, mpq_denref(x[k])), mpz_mul(w[k], w[k], mpq_numref(x[k]));
    mpz_gcd(c->u, w[0], w[1]), mpz_gcd(c->u, c->u, w[2]);
    for (int k = 0; k < 3; ++k) mpz_divexact(w[k], w[k], c->u);
  }
  mpq_clears(t, u, NULL);
  return opposite ? say(c, "contact %lu: the edges are opposite", i, 0) : NULL;
}

/* out = det[a, b, d] = a . (b x d). */
static void det3(egc *c, mpz_t out, mpz_t *a, mpz_t *b, mpz_t *d) {
  mpz_mul(c->t, b[1], d[2]), mpz_submul(c->t, b[2], d[1]), mpz_mul(out, a[0], c->t);
  mpz_mul(c->t, b[2], d[0]), mpz_submul(c->t, b[0], d[2]), mpz_addmul(out, a[1], c->t);
  mpz_mul(c->t, b[0], d[1]), mpz_submul(c->t, b[1], d[0]), mpz_addmul(out, a[2], c->t);
}

static void dot(mpz_t out, mpz_srcptr v, mpz_t *w) {
  mpz_mul(out, v, w[0]), mpz_addmul(out, v + 1, w[1]), mpz_addmul(out, v + 2, w[2]);
}

const char *egc_fc(egc *c, const unsigned long *g, const unsigned long basis[3], mpz_srcptr lambda) {
  unsigned long sg[3];
  const unsigned m = 2 * c->arity;
  mpz_t *w[6];
  if (!sorted(c, g, sg)) return "a contact index is repeated or out of range";
  for (unsigned k = 0; k < m; ++k) w[k] = c->w[2 * g[k / 2] + k % 2];
  for (unsigned k = 0; k < 3; ++k)
    if (basis[k] >= m || (k && basis[k] <= basis[k - 1])) return "the basis is not three ascending positions";
  mpz_set_ui(c->s[0], 0), mpz_set_ui(c->s[1], 0), mpz_set_ui(c->s[2], 0);
  for (unsigned k = 0; k < m; ++k) {
    if (mpz_sgn(lambda + k) <= 0) return say(c, "lambda[%lu] is not > 0", k, 0);
    for (int j = 0; j < 3; ++j) mpz_addmul(c->s[j], lambda + k, w[k][j]);
  }
  if (mpz_sgn(c->s[0]) || mpz_sgn(c->s[1]) || mpz_sgn(c->s[2])) return "sum of lambda*w is not 0";
  for (unsigned a = 0; a < m; ++a) /* complete: no lexicographically earlier triple independent */
    for (unsigned b = a + 1; b < m; ++b)
      for (unsigned d = b + 1; d < m; ++d) {
        int is_basis = a == basis[0] && b == basis[1] && d == basis[2];
        if (!is_basis && !c->complete) continue;
        det3(c, c->u, w[a], w[b], w[d]);
        if (is_basis && !mpz_sgn(c->u)) return "the basis wrenches are dependent";
        if (is_basis) goto independent;
        if (mpz_sgn(c->u)) return "the basis is not the first independent triple of positions";
      }
independent:
  if (!c->complete) return NULL;
  unsigned char *f = &c->mark[rank_of(c, sg)];
  if (*f & FC) return "the grasp is proved FC twice";
  if (*f & (NOT_FC | COVERED)) return "the grasp is proved both FC and not FC";
  *f |= FC;
  return NULL;
}

/* Marks every grasp of a cover's ascending contacts; fails if none was new or if one is FC. */
static const char *mark_cover(egc *c, const unsigned long *ct, size_t m) {
  unsigned long g[3];
  unsigned long long fresh = 0;
  for (size_t a = 0; a < m; ++a)
    for (size_t b = a + 1; b < m; ++b)
      for (size_t d = c->arity == 3 ? b + 1 : m - 1; d < m; ++d) {
        g[0] = ct[a], g[1] = ct[b], g[2] = ct[d];
        unsigned char *f = &c->mark[rank_of(c, g)];
        if (*f & FC) return say(c, "the grasp %lu %lu ... is proved both FC and not FC", g[0], g[1]);
        if (*f & (NOT_FC | COVERED))
          ++c->again;
        else
          ++fresh, ++c->fresh;
        *f |= COVERED;
      }
  return fresh ? NULL : "every grasp of the cover is already proved not FC (a redundant line)";
}

/* Complete mode: 1 if an earlier cover listed exactly the contacts ct[0..m) (a repeated line
 * with another normal), else records them and returns 0; -1 if out of memory. */
static int list_seen_before(egc *c, const unsigned long *ct, size_t m) {
  size_t h = m;
  for (size_t k = 0; k < m; ++k) h = h * 1000003u + ct[k];
  if (2 * (c->lists_n + 1) > c->lslots || c->lists_n + m + 1 > c->lists_cap) { /* grow both */
    size_t cap = 2 * (c->lists_cap + m + 1), slots = c->lslots ? 2 * c->lslots : 64;
    unsigned long *lists = realloc(c->lists, cap * sizeof *lists);
    if (!lists) return -1;
    c->lists = lists, c->lists_cap = cap;
    if (2 * (c->lists_n + 1) > c->lslots) {
      size_t *lslot = calloc(slots, sizeof *lslot);
      if (!lslot) return -1;
      for (size_t k = 0; k < c->lslots; ++k) /* rehash the offsets */
        if (c->lslot[k]) {
          const unsigned long *e = c->lists + c->lslot[k] - 1;
          size_t g = e[0];
          for (size_t j = 0; j < e[0]; ++j) g = g * 1000003u + e[1 + j];
          while (lslot[g % slots]) ++g;
          lslot[g % slots] = c->lslot[k];
        }
      free(c->lslot), c->lslot = lslot, c->lslots = slots;
    }
  }
  for (;; ++h) {
    const size_t at = c->lslot[h % c->lslots];
    if (!at) break;
    const unsigned long *e = c->lists + at - 1;
    if (e[0] == m && !memcmp(e + 1, ct, m * sizeof *ct)) return 1;
  }
  c->lslot[h % c->lslots] = c->lists_n + 1;
  c->lists[c->lists_n] = m;
  memcpy(c->lists + c->lists_n + 1, ct, m * sizeof *ct);
  c->lists_n += m + 1;
  return 0;
}

/* Complete mode: 1 if the primitive normal v was the normal of an earlier cover (the same plane,
 * so the same maximal contact list: a repeated line), else records it and returns 0; -1 if out of
 * memory. */
static int seen_before(egc *c, mpz_srcptr v) {
  if (2 * (c->seen_n + 1) > c->slots) { /* grow: keep the table at most half full */
    size_t slots = c->slots ? 2 * c->slots : 64, *slot = calloc(slots, sizeof *slot);
    mpz_t(*seen)[3] = realloc(c->seen, slots / 2 * sizeof *seen);
    if (!slot || !seen) return free(slot), c->seen = seen ? seen : c->seen, -1;
    c->seen = seen;
    free(c->slot), c->slot = slot, c->slots = slots;
    for (size_t k = 0; k < c->seen_n; ++k) { /* rehash */
      size_t h = 0;
      for (int j = 0; j < 3; ++j) h = h * 1000003u + mpz_fdiv_ui(c->seen[k][j], 4294967291u);
      while (c->slot[h % c->slots]) ++h;
      c->slot[h % c->slots] = k + 1;
    }
  }
  size_t h = 0;
  for (int j = 0; j < 3; ++j) h = h * 1000003u + mpz_fdiv_ui(v + j, 4294967291u);
  for (;; ++h) {
    const size_t k = c->slot[h % c->slots];
    if (!k) break;
    if (!mpz_cmp(c->seen[k - 1][0], v) && !mpz_cmp(c->seen[k - 1][1], v + 1) && !mpz_cmp(c->seen[k - 1][2], v + 2))
      return 1;
  }
  mpz_t *e = c->seen[c->seen_n];
  mpz_init_set(e[0], v), mpz_init_set(e[1], v + 1), mpz_init_set(e[2], v + 2);
  c->slot[h % c->slots] = ++c->seen_n;
  return 0;
}

const char *egc_not_fc(egc *c, mpz_srcptr v, const unsigned long *ct, size_t m, int cover) {
  unsigned long sg[3];
  if (!mpz_sgn(v) && !mpz_sgn(v + 1) && !mpz_sgn(v + 2)) return "the normal is the zero vector";
  if (!cover && (m != c->arity || !sorted(c, ct, sg))) return "a contact index is repeated or out of range";
  if (cover && m < c->arity) return "the cover has fewer contacts than a grasp: it proves nothing";
  for (size_t k = 0; k < m; ++k) {
    if (ct[k] >= c->n || (cover && k && ct[k] <= ct[k - 1])) return "the contacts are not ascending and in range";
    for (int e = 0; e < 2; ++e) {
      dot(c->u, v, c->w[2 * ct[k] + e]);
      if (mpz_sgn(c->u) < 0) {
        snprintf(c->msg, sizeof c->msg, "normal . w < 0 for contact %lu's %s edge: the plane cuts that wrench",
                 ct[k], e ? "right" : "left");
        return c->msg;
      }
    }
  }
  if (!c->complete) return NULL;
  if (!cover) {
    unsigned char *f = &c->mark[rank_of(c, sg)];
    if (*f & NOT_FC) return "the grasp is proved not FC twice";
    if (*f & FC) return "the grasp is proved both FC and not FC";
    *f |= NOT_FC;
    return NULL;
  }
  /* A cover: primitive v, on the planes of two independent wrenches, listing every contact on
   * its closed side, proving some grasp no earlier line proved. */
  mpz_gcd(c->u, v, v + 1), mpz_gcd(c->u, c->u, v + 2);
  if (mpz_cmp_ui(c->u, 1)) return "the normal is not primitive (its components have a common factor)";
  if (c->stopped) return "refused on sight: an earlier cover failed (it proved nothing new, or a grasp also proved FC)";
  switch (seen_before(c, v)) {
    case 1: return "the same cover (normal) as an earlier line: a repeated line";
    case -1: return "out of memory";
    default: break;
  }
  switch (list_seen_before(c, ct, m)) {
    case 1: return "the same contacts as an earlier cover: a repeated line";
    case -1: return "out of memory";
    default: break;
  }
  long zero = -1, second = 0;
  size_t p = 0;
  for (unsigned long k = 0; k < 2 * c->n; ++k) {
    dot(c->u, v, c->w[k]);
    int s = mpz_sgn(c->u);
    if (s == 0 && zero < 0) zero = (long)k;
    if (s == 0 && zero >= 0 && !second) { /* independent of the first zero: cross product != 0 */
      mpz_t *a = c->w[zero], *b = c->w[k];
      for (int j = 0; j < 3; ++j) {
        mpz_mul(c->t, a[(j + 1) % 3], b[(j + 2) % 3]), mpz_submul(c->t, a[(j + 2) % 3], b[(j + 1) % 3]);
        second |= mpz_sgn(c->t) != 0;
      }
    }
    if (k % 2 == 0) continue;
    unsigned long ci = k / 2;
    int listed = p < m && ct[p] == ci;
    p += listed;
    dot(c->t, v, c->w[k - 1]);
    if (!listed && s >= 0 && mpz_sgn(c->t) >= 0)
      return say(c, "contact %lu has both wrenches on the normal's side but is not listed", ci, 0);
  }
  if (!second) return "the normal is not on the planes of two independent wrenches";
  const char *why = mark_cover(c, ct, m);
  if (why) c->stopped = 1;
  return why;
}

const char *egc_listed(egc *c, const unsigned long *g) {
  unsigned long sg[3];
  if (!sorted(c, g, sg)) return "a contact index is repeated or out of range";
  unsigned char *f = &c->mark[rank_of(c, sg)];
  if (*f & LISTED) return "the grasp is listed twice";
  *f |= LISTED;
  return NULL;
}

const char *egc_finish(egc *c, int have_list) {
  unsigned long g[3] = {0, 0, 0};
  const char *first = NULL;
  c->fc = c->not_fc = 0;
  for (g[0] = 0; g[0] < c->n; ++g[0])
    for (g[1] = g[0] + 1; g[1] < c->n; ++g[1])
      for (g[2] = c->arity == 3 ? g[1] + 1 : 0; g[2] < (c->arity == 3 ? c->n : 1); ++g[2]) {
        unsigned char f = c->mark[rank_of(c, g)];
        int fc = (f & FC) != 0, nf = (f & (NOT_FC | COVERED)) != 0;
        c->fc += fc, c->not_fc += nf;
        const char *why = fc && nf             ? "is proved both FC and not FC"
                          : !fc && !nf         ? "is not proved (no line proves it FC or not FC)"
                          : !have_list         ? NULL
                          : fc && !(f & LISTED) ? "is FC but not in the grasp list"
                          : !fc && (f & LISTED) ? "is in the grasp list but proved not FC"
                                                : NULL;
        if (why && !first) {
          if (c->arity == 3)
            snprintf(c->msg, sizeof c->msg, "grasp %lu %lu %lu %s", g[0], g[1], g[2], why);
          else
            snprintf(c->msg, sizeof c->msg, "grasp %lu %lu %s", g[0], g[1], why);
          first = c->msg;
        }
      }
  return first;
}

void egc_counts(const egc *c, unsigned long long *grasps, unsigned long long *fc, unsigned long long *not_fc) {
  *grasps = c->grasps, *fc = c->fc, *not_fc = c->not_fc;
}

void egc_work(const egc *c, unsigned long long *fresh, unsigned long long *again) {
  *fresh = c->fresh, *again = c->again;
}
