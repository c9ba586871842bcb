/* The spatial proof checks: see spatial_core.h. */
#include "spatial_core.h"

#include <stdio.h>
#include <stdlib.h>

struct egs {
  unsigned long n;
  unsigned arity;
  unsigned long *count; /* generators per contact */
  mpz_t (**w)[6];       /* w[i][k]: contact i's primitive generator k */
  mpz_t m[6][6], s, t, prev;
  char msg[200];
};

egs *egs_new(unsigned long n, unsigned arity) {
  egs *c = calloc(1, sizeof *c);
  if (!c || arity < 1 || arity > 8) return free(c), NULL; /* before any mpz is initialised */
  c->n = n, c->arity = arity;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) mpz_init(c->m[i][j]);
  mpz_inits(c->s, c->t, c->prev, NULL);
  c->count = calloc(n + 1, sizeof *c->count);
  c->w = calloc(n + 1, sizeof *c->w);
  if (!c->count || !c->w) return egs_free(c), NULL;
  return c;
}

void egs_free(egs *c) {
  if (!c) return;
  if (c->w && c->count) {
    for (unsigned long i = 0; i < c->n; ++i) {
      for (unsigned long k = 0; c->w[i] && k < c->count[i]; ++k)
        for (int j = 0; j < 6; ++j) mpz_clear(c->w[i][k][j]);
      free(c->w[i]);
    }
  }
  free(c->w);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) mpz_clear(c->m[i][j]);
  mpz_clears(c->s, c->t, c->prev, NULL);
  free(c->count);
  free(c);
}

/* out = the primitive integer vector positively proportional to the rational q[0..5] (nonzero). */
static void primitive6(mpz_t *out, mpq_t *q) {
  mpz_t l, g;
  mpz_init_set_ui(l, 1), mpz_init_set_ui(g, 0);
  for (int k = 0; k < 6; ++k) mpz_lcm(l, l, mpq_denref(q[k]));
  for (int k = 0; k < 6; ++k) {
    mpz_divexact(out[k], l, mpq_denref(q[k]));
    mpz_mul(out[k], out[k], mpq_numref(q[k]));
    mpz_gcd(g, g, out[k]);
  }
  for (int k = 0; k < 6; ++k) mpz_divexact(out[k], out[k], g);
  mpz_clears(l, g, NULL);
}

const char *egs_contact(egs *c, unsigned long i, mpq_srcptr q, unsigned long m, mpq_srcptr e) {
  if (i >= c->n || c->w[i]) return "contact index out of range or repeated";
  if (m == 0) return "a contact needs at least one edge";
  if (mpq_sgn(q + 6) < 0) return "gamma < 0";
  const int soft = mpq_sgn(q + 6) > 0;
  const int has_n = mpq_sgn(q + 3) || mpq_sgn(q + 4) || mpq_sgn(q + 5);
  if (soft && !has_n) return "a soft finger (gamma > 0) needs a nonzero normal";
  c->count[i] = soft ? 2 * m : m;
  c->w[i] = malloc(c->count[i] * sizeof *c->w[i]);
  if (!c->w[i]) return "out of memory";
  mpq_t r[6], en, nn, k;
  for (int j = 0; j < 6; ++j) mpq_init(r[j]);
  mpq_inits(en, nn, k, NULL);
  const char *why = NULL;
  /* n.n */
  for (int j = 0; j < 3; ++j) mpq_mul(k, q + 3 + j, q + 3 + j), mpq_add(nn, nn, k);
  unsigned long out = 0;
  for (unsigned long j = 0; j < m && !why; ++j) {
    mpq_srcptr x = e + 3 * j;
    if (!mpq_sgn(x) && !mpq_sgn(x + 1) && !mpq_sgn(x + 2)) {
      why = "an edge is the zero vector";
      break;
    }
    mpq_set_ui(en, 0, 1);
    for (int a = 0; a < 3; ++a) mpq_mul(k, x + a, q + 3 + a), mpq_add(en, en, k);
    if (has_n && mpq_sgn(en) <= 0) {
      why = "an edge has e.n <= 0 (it does not point into the object)";
      break;
    }
    for (int a = 0; a < 3; ++a) mpq_set(r[a], x + a);
    /* p × e */
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3, d = (a + 2) % 3;
      mpq_mul(r[3 + a], q + b, x + d);
      mpq_mul(k, q + d, x + b);
      mpq_sub(r[3 + a], r[3 + a], k);
    }
    for (int s = 0; s < (soft ? 2 : 1); ++s) {
      mpq_t tw[6];
      for (int a = 0; a < 6; ++a) mpq_init(tw[a]), mpq_set(tw[a], r[a]);
      if (soft) { /* ± gamma (e.n / n.n) n */
        mpq_div(k, en, nn);
        mpq_mul(k, k, q + 6);
        if (s) mpq_neg(k, k);
        for (int a = 0; a < 3; ++a) {
          mpq_t u;
          mpq_init(u), mpq_mul(u, k, q + 3 + a), mpq_add(tw[3 + a], tw[3 + a], u), mpq_clear(u);
        }
      }
      for (int a = 0; a < 6; ++a) mpz_init(c->w[i][out][a]);
      primitive6(c->w[i][out], tw);
      ++out;
      for (int a = 0; a < 6; ++a) mpq_clear(tw[a]);
    }
  }
  for (int j = 0; j < 6; ++j) mpq_clear(r[j]);
  mpq_clears(en, nn, k, NULL);
  if (why) { /* keep what was built, so that egs_free frees it */
    c->count[i] = out;
    return why;
  }
  return NULL;
}

unsigned long egs_generators(const egs *c, unsigned long i) { return i < c->n ? c->count[i] : 0; }
const mpz_t *egs_wrench(const egs *c, unsigned long i, unsigned long k) { return (const mpz_t *)c->w[i][k]; }

/* NULL if the grasp's contacts are distinct, in range and read; else why not. */
static const char *grasp_problem(const egs *c, const unsigned long *g) {
  for (unsigned a = 0; a < c->arity; ++a) {
    if (g[a] >= c->n || !c->w[g[a]]) return "contact index out of range";
    for (unsigned b = 0; b < a; ++b)
      if (g[a] == g[b]) return "a contact is repeated in the grasp";
  }
  return NULL;
}

unsigned long egs_grasp_wrenches(const egs *c, const unsigned long *g) {
  unsigned long t = 0;
  for (unsigned a = 0; a < c->arity; ++a) t += g[a] < c->n ? c->count[g[a]] : 0;
  return t;
}

/* The wrench at position k of the grasp. */
static const mpz_t *at(const egs *c, const unsigned long *g, unsigned long k) {
  for (unsigned a = 0; a < c->arity; ++a) {
    if (k < c->count[g[a]]) return (const mpz_t *)c->w[g[a]][k];
    k -= c->count[g[a]];
  }
  return NULL;
}

/* The rank of k <= 6 wrenches of Z^6 (fraction-free elimination in c->m). */
static int rank_of(egs *c, const mpz_t *const *v, int k) {
  for (int r = 0; r < k; ++r)
    for (int col = 0; col < 6; ++col) mpz_set(c->m[r][col], v[r][col]);
  mpz_set_ui(c->prev, 1);
  int rank = 0;
  for (int col = 0; col < 6 && rank < k; ++col) {
    int p = rank;
    while (p < k && !mpz_sgn(c->m[p][col])) ++p;
    if (p == k) continue;
    if (p != rank)
      for (int j = 0; j < 6; ++j) mpz_swap(c->m[p][j], c->m[rank][j]);
    for (int r = rank + 1; r < k; ++r) {
      for (int j = col + 1; j < 6; ++j) {
        mpz_mul(c->t, c->m[rank][col], c->m[r][j]);
        mpz_submul(c->t, c->m[r][col], c->m[rank][j]);
        mpz_divexact(c->m[r][j], c->t, c->prev);
      }
      mpz_set_ui(c->m[r][col], 0);
    }
    mpz_set(c->prev, c->m[rank][col]);
    ++rank;
  }
  return rank;
}

const char *egs_fc(egs *c, const unsigned long *g, const unsigned long basis[6], mpz_srcptr lambda, int first) {
  const char *why = grasp_problem(c, g);
  if (why) return why;
  const unsigned long total = egs_grasp_wrenches(c, g);
  for (int k = 0; k < 6; ++k) {
    if (basis[k] >= total) return "a basis position is out of range";
    if (k > 0 && basis[k] <= basis[k - 1]) return "the basis positions are not strictly ascending";
  }
  for (int a = 0; a < 6; ++a) {
    mpz_set_ui(c->s, 0);
    for (unsigned long k = 0; k < total; ++k) {
      if (a == 0 && mpz_sgn(lambda + k) <= 0) {
        snprintf(c->msg, sizeof c->msg, "lambda %lu is not > 0", k);
        return c->msg;
      }
      mpz_addmul(c->s, lambda + k, at(c, g, k)[a]);
    }
    if (mpz_sgn(c->s)) return "the sum of lambda w is not 0";
  }
  const mpz_t *v[6];
  for (int k = 0; k < 6; ++k) v[k] = at(c, g, basis[k]);
  if (rank_of(c, v, 6) < 6) return "the basis wrenches are linearly dependent";
  if (!first) return NULL;
  /* The lexicographically first independent positions: every position skipped before basis[i]
   * depends on basis[0 .. i-1]. */
  int i = 0;
  for (unsigned long j = 0; j < basis[5]; ++j) {
    if (j == basis[i]) {
      ++i;
      continue;
    }
    for (int k = 0; k < i; ++k) v[k] = at(c, g, basis[k]);
    v[i] = at(c, g, j);
    if (rank_of(c, v, i + 1) > i) return "the basis is not the lexicographically first independent one";
  }
  return NULL;
}

const char *egs_not_fc(egs *c, mpz_srcptr v, const unsigned long *g) {
  const char *why = grasp_problem(c, g);
  if (why) return why;
  if (!mpz_sgn(v) && !mpz_sgn(v + 1) && !mpz_sgn(v + 2) && !mpz_sgn(v + 3) && !mpz_sgn(v + 4) && !mpz_sgn(v + 5))
    return "the normal is 0";
  const unsigned long total = egs_grasp_wrenches(c, g);
  for (unsigned long k = 0; k < total; ++k) {
    const mpz_t *w = at(c, g, k);
    mpz_set_ui(c->s, 0);
    for (int a = 0; a < 6; ++a) mpz_addmul(c->s, v + a, w[a]);
    if (mpz_sgn(c->s) < 0) {
      snprintf(c->msg, sizeof c->msg, "v.w < 0 for wrench %lu", k);
      return c->msg;
    }
  }
  return NULL;
}
