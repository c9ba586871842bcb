/* Quality certificates: see quality_core.h. */
#include "quality_core.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_POINTS 27 /* Linf of a triple: 3^3 */

typedef struct {
  mpq_t p[2], f[2][2]; /* position; the normalised left and right forces */
  const char *bad;     /* NULL, or why the normalised forces are not rational (static text) */
  mpq_t bad_value;     /* the rational whose square root is irrational */
} contact;

struct egq {
  unsigned long n;
  unsigned arity;
  int metric, normalise, max_radius, claim;
  mpq_t cx, cy, rho, value;
  contact *c;
  const char *unready;
  mpq_t pt[MAX_POINTS][3], w[6][3]; /* a line's points and boundary wrenches */
  mpq_t t, u, h, n2, d, e2, best, nrm[3], a[3], b[3];
  mpz_t z[4];
  char msg[400];
};

/* A rational's square root into out if it is rational (1), else 0. */
static int rational_sqrt(mpq_t out, mpq_srcptr x) {
  if (mpq_sgn(x) < 0 || !mpz_perfect_square_p(mpq_numref(x)) || !mpz_perfect_square_p(mpq_denref(x))) return 0;
  mpz_sqrt(mpq_numref(out), mpq_numref(x));
  mpz_sqrt(mpq_denref(out), mpq_denref(x));
  mpq_canonicalize(out);
  return 1;
}

egq *egq_new(unsigned long n, unsigned arity, int metric, int normalise, mpq_srcptr cx, mpq_srcptr cy,
             mpq_srcptr rho, int max_radius, int claim, mpq_srcptr value) {
  if (arity < 1 || arity > 3 || n > (1ul << 20) || metric < EGQ_L1 || metric > EGQ_LINF || normalise < EGQ_NONE ||
      normalise > EGQ_EDGE || claim < EGQ_EQUAL || claim > EGQ_AT_MOST)
    return NULL;
  egq *q = calloc(1, sizeof *q);
  if (!q) return NULL;
  q->c = calloc(n + 1, sizeof *q->c);
  if (!q->c) return free(q), NULL;
  q->n = n, q->arity = arity, q->metric = metric, q->normalise = normalise, q->max_radius = max_radius, q->claim = claim;
  mpq_inits(q->cx, q->cy, q->rho, q->value, q->t, q->u, q->h, q->n2, q->d, q->e2, q->best, NULL);
  mpq_set(q->cx, cx), mpq_set(q->cy, cy), mpq_set(q->value, value);
  if (!max_radius) mpq_set(q->rho, rho);
  for (int k = 0; k < 3; ++k) mpq_inits(q->nrm[k], q->a[k], q->b[k], NULL);
  for (int k = 0; k < MAX_POINTS; ++k) mpq_inits(q->pt[k][0], q->pt[k][1], q->pt[k][2], NULL);
  for (int k = 0; k < 6; ++k) mpq_inits(q->w[k][0], q->w[k][1], q->w[k][2], NULL);
  for (int k = 0; k < 4; ++k) mpz_init(q->z[k]);
  for (unsigned long i = 0; i < n; ++i) {
    contact *c = &q->c[i];
    mpq_inits(c->p[0], c->p[1], c->f[0][0], c->f[0][1], c->f[1][0], c->f[1][1], c->bad_value, NULL);
  }
  return q;
}

void egq_free(egq *q) {
  if (!q) return;
  for (unsigned long i = 0; i < q->n; ++i) {
    contact *c = &q->c[i];
    mpq_clears(c->p[0], c->p[1], c->f[0][0], c->f[0][1], c->f[1][0], c->f[1][1], c->bad_value, NULL);
  }
  mpq_clears(q->cx, q->cy, q->rho, q->value, q->t, q->u, q->h, q->n2, q->d, q->e2, q->best, NULL);
  for (int k = 0; k < 3; ++k) mpq_clears(q->nrm[k], q->a[k], q->b[k], NULL);
  for (int k = 0; k < MAX_POINTS; ++k) mpq_clears(q->pt[k][0], q->pt[k][1], q->pt[k][2], NULL);
  for (int k = 0; k < 6; ++k) mpq_clears(q->w[k][0], q->w[k][1], q->w[k][2], NULL);
  for (int k = 0; k < 4; ++k) mpz_clear(q->z[k]);
  free(q->c), free(q);
}

/* out = x·y for 2-vectors of rationals. */
static void dot2(mpq_t out, mpq_t tmp, mpq_srcptr x0, mpq_srcptr x1, mpq_srcptr y0, mpq_srcptr y1) {
  mpq_mul(out, x0, y0), mpq_mul(tmp, x1, y1), mpq_add(out, out, tmp);
}

/* The scales of a contact's edges (quality.cpp's edge_scales, in rationals): the normalised force
 * is s·e. 0 and c->bad set if a square root is irrational. */
void egq_contact(egq *q, unsigned long i, mpq_srcptr c6) {
  if (i >= q->n) return;
  contact *c = &q->c[i];
  mpq_srcptr l0 = c6 + 2, l1 = c6 + 3, r0 = c6 + 4, r1 = c6 + 5;
  mpq_t s[2], ll, rr, b0, b1, lb, t;
  mpq_inits(s[0], s[1], ll, rr, b0, b1, lb, t, NULL);
  mpq_set(c->p[0], c6), mpq_set(c->p[1], c6 + 1);
  dot2(ll, t, l0, l1, l0, l1), dot2(rr, t, r0, r1, r0, r1);
  mpq_set_ui(s[0], 1, 1), mpq_set_ui(s[1], 1, 1);
  c->bad = NULL;
  if (q->normalise == EGQ_EDGE) { /* s = 1/|e| */
    for (int k = 0; k < 2 && !c->bad; ++k) {
      mpq_inv(t, k ? rr : ll);
      if (!rational_sqrt(s[k], t)) c->bad = "a unit edge needs the square root of", mpq_set(c->bad_value, t);
    }
  } else if (q->normalise == EGQ_NORMAL) { /* b = |r| l + |l| r ∝ t l + r, t = |r|/|l|; s_e = |b| / (e·b) */
    mpq_t tt, bl;
    mpq_inits(tt, bl, NULL);
    mpq_div(t, rr, ll);
    if (!rational_sqrt(tt, t)) c->bad = "the unit normal needs the square root of", mpq_set(c->bad_value, t);
    if (!c->bad) {
      mpq_mul(b0, tt, l0), mpq_add(b0, b0, r0);
      mpq_mul(b1, tt, l1), mpq_add(b1, b1, r1);
      dot2(t, lb, b0, b1, b0, b1);
      if (!rational_sqrt(bl, t)) c->bad = "the unit normal needs the square root of", mpq_set(c->bad_value, t);
    }
    for (int k = 0; k < 2 && !c->bad; ++k) {
      dot2(lb, t, k ? r0 : l0, k ? r1 : l1, b0, b1);
      if (mpq_sgn(lb) <= 0) c->bad = "the edges are opposite: no normal, ", mpq_set(c->bad_value, lb);
      else mpq_div(s[k], bl, lb);
    }
    mpq_clears(tt, bl, NULL);
  }
  for (int k = 0; k < 2; ++k) {
    mpq_mul(c->f[k][0], k ? r0 : l0, s[k]);
    mpq_mul(c->f[k][1], k ? r1 : l1, s[k]);
  }
  mpq_clears(s[0], s[1], ll, rr, b0, b1, lb, t, NULL);
}

const char *egq_ready(egq *q) {
  if (!q->max_radius) return NULL;
  mpq_t r2, dx, dy, t;
  mpq_inits(r2, dx, dy, t, NULL);
  for (unsigned long i = 0; i < q->n; ++i) { /* the largest |p - c|² */
    mpq_sub(dx, q->c[i].p[0], q->cx), mpq_sub(dy, q->c[i].p[1], q->cy);
    dot2(q->t, t, dx, dy, dx, dy);
    if (mpq_cmp(q->t, r2) > 0) mpq_set(r2, q->t);
  }
  q->unready = !mpq_sgn(r2)                 ? "max-radius: every contact is at the center (radius 0)"
               : !rational_sqrt(q->rho, r2) ? "max-radius: the largest squared distance from the center to a contact is "
                                              "not a rational square, so the torque scale is irrational: no quality "
                                              "certificate can be checked (give --torque-scale R)"
                                            : NULL;
  mpq_clears(r2, dx, dy, t, NULL);
  return q->unready;
}

/* x as text, abbreviated past 60 characters ("123...789 (N chars)"), into a static ring buffer. */
static const char *brief(mpq_srcptr x) {
  static char ring[4][96];
  static int next;
  char *out = ring[next++ % 4], *s = mpq_get_str(NULL, 10, x);
  const size_t len = strlen(s);
  if (len <= 60) snprintf(out, 96, "%s", s);
  else snprintf(out, 96, "%.25s...%s (%zu chars)", s, s + len - 25, len);
  free(s);
  return out;
}

static const char *metric_name(int m) { return m == EGQ_L1 ? "L1" : "Linf"; }
static const char *norm_name(int n) { return n == EGQ_NONE ? "none" : n == EGQ_EDGE ? "edge" : "normal"; }

char *egq_header(const egq *q) {
  char *s = NULL;
  if (q->max_radius)
    gmp_asprintf(&s, "q %u %lu %s %Qd %Qd max-radius %s", q->arity, q->n, metric_name(q->metric), q->cx, q->cy,
                 norm_name(q->normalise));
  else
    gmp_asprintf(&s, "q %u %lu %s %Qd %Qd %Qd %s", q->arity, q->n, metric_name(q->metric), q->cx, q->cy, q->rho,
                 norm_name(q->normalise));
  return s;
}

char *egq_claim_text(const egq *q) {
  static const char *rel[] = {"=", ">=", "<="};
  char *s = NULL;
  if (q->max_radius)
    gmp_asprintf(&s, "%s eps^2 %s %Qd (center (%Qd, %Qd), torque scale max-radius, normalise %s)", metric_name(q->metric),
                 rel[q->claim], q->value, q->cx, q->cy, norm_name(q->normalise));
  else
    gmp_asprintf(&s, "%s eps^2 %s %Qd (center (%Qd, %Qd), torque scale %Qd, normalise %s)", metric_name(q->metric),
                 rel[q->claim], q->value, q->cx, q->cy, q->rho, norm_name(q->normalise));
  return s;
}

/* ---- the line's grammar: fields separated by one space, canonical numbers ---- */

/* The next field (the line was checked for single spaces); NULL after the last one. */
static char *next_field(char **pos) {
  char *f = *pos, *end;
  if (!f) return NULL;
  end = strchr(f, ' ');
  if (end) *end = 0;
  *pos = end ? end + 1 : NULL;
  return f;
}

/* -?(0|[1-9][0-9]*), no "-0", at most 100000 digits. */
static int integer_text(const char *s) {
  const char *d = s + (*s == '-');
  const size_t len = strlen(d);
  return *d && len <= 100000 && !(*d == '0' && (d[1] || d != s)) && strspn(d, "0123456789") == len;
}

/* An index 0|[1-9][0-9]* below limit into *out; 0 if malformed. */
static int index_text(const char *s, unsigned long limit, unsigned long *out) {
  if (!s || !*s || (*s == '0' && s[1]) || strspn(s, "0123456789") != strlen(s) || strlen(s) > 9) return 0;
  *out = strtoul(s, NULL, 10);
  return *out < limit;
}

/* A rational in lowest terms (integer or integer/denominator, denominator > 1); 0 if malformed. */
static int rational_text(char *s, mpq_t out) {
  char *slash = strchr(s, '/');
  if (slash) *slash = 0;
  if (!integer_text(s) || (slash && (slash[1] == '-' || !integer_text(slash + 1)))) return 0;
  mpz_set_str(mpq_numref(out), s, 10);
  mpz_set_ui(mpq_denref(out), 1);
  if (!slash) return 1;
  mpz_set_str(mpq_denref(out), slash + 1, 10);
  if (mpz_cmp_ui(mpq_denref(out), 1) <= 0) return 0;
  mpz_t g;
  mpz_init(g), mpz_gcd(g, mpq_numref(out), mpq_denref(out));
  const int lowest = !mpz_cmp_ui(g, 1);
  mpz_clear(g);
  return lowest;
}

static int fail(egq *q, const char **why, int code, const char *text) {
  *why = text;
  (void)q;
  return code;
}

/* out = n·x for a 3-vector of rationals. */
static void dot3(egq *q, mpq_t out, mpq_t *n, mpq_t *x) {
  mpq_mul(out, n[0], x[0]), mpq_mul(q->t, n[1], x[1]), mpq_add(out, out, q->t);
  mpq_mul(q->t, n[2], x[2]), mpq_add(out, out, q->t);
}

/* The grasp's points from its contacts (L1: 2m, Linf: 3^m); returns how many. */
static unsigned points(egq *q, const unsigned long *g) {
  const unsigned m = q->arity;
  for (unsigned k = 0; k < 2 * m; ++k) {
    contact *c = &q->c[g[k / 2]];
    mpq_t *f = c->f[k % 2], *w = q->w[k];
    mpq_set(w[0], f[0]), mpq_set(w[1], f[1]);
    mpq_sub(q->a[0], c->p[0], q->cx), mpq_sub(q->a[1], c->p[1], q->cy); /* (p - c) x f / rho */
    mpq_mul(w[2], q->a[0], f[1]), mpq_mul(q->t, q->a[1], f[0]), mpq_sub(w[2], w[2], q->t);
    mpq_div(w[2], w[2], q->rho);
  }
  if (q->metric == EGQ_L1) {
    for (unsigned k = 0; k < 2 * m; ++k)
      for (int j = 0; j < 3; ++j) mpq_set(q->pt[k][j], q->w[k][j]);
    return 2 * m;
  }
  unsigned count = 1;
  for (unsigned k = 0; k < m; ++k) count *= 3;
  for (unsigned k = 0; k < count; ++k) {
    unsigned rest = k;
    for (int j = 0; j < 3; ++j) mpq_set_ui(q->pt[k][j], 0, 1);
    for (unsigned c = m; c-- > 0; rest /= 3)
      if (rest % 3)
        for (int j = 0; j < 3; ++j) mpq_add(q->pt[k][j], q->pt[k][j], q->w[2 * c + rest % 3 - 1][j]);
  }
  return count;
}

/* Orders directed edges (pairs of point indices). */
static int edge_cmp(const void *x, const void *y) {
  const unsigned *a = x, *b = y;
  return a[0] != b[0] ? (a[0] < b[0] ? -1 : 1) : a[1] != b[1] ? (a[1] < b[1] ? -1 : 1) : 0;
}

int egq_line(egq *q, char *fields, const char **why) {
  char *pos = fields, *f;
  unsigned long g[3], count, facet[3 * 2 * MAX_POINTS];
  const unsigned m = q->arity;
  if (q->unready) return fail(q, why, EGQ_UNUSABLE, q->unready);
  const size_t len = strlen(fields);
  if (!len || fields[0] == ' ' || fields[len - 1] == ' ' || strstr(fields, "  "))
    return fail(q, why, EGQ_MALFORMED, "empty field (two spaces, or a space at the start or end of the line)");
  for (unsigned k = 0; k < m; ++k) {
    if (!index_text(next_field(&pos), q->n, &g[k])) return fail(q, why, EGQ_MALFORMED, "expected a contact index below N");
    if (k && g[k] <= g[k - 1]) return fail(q, why, EGQ_MALFORMED, "contact indices must be strictly ascending");
  }
  for (unsigned k = 0; k < m; ++k)
    if (q->c[g[k]].bad) {
      snprintf(q->msg, sizeof q->msg, "contact %lu: %s %s, not a rational square: its normalised wrenches are irrational, "
               "so no quality certificate exists (--normalise none, or edges of rational length)", g[k], q->c[g[k]].bad,
               brief(q->c[g[k]].bad_value));
      return fail(q, why, EGQ_UNUSABLE, q->msg);
    }
  if (!(f = next_field(&pos)) || !rational_text(f, q->e2) || mpq_sgn(q->e2) < 0)
    return fail(q, why, EGQ_MALFORMED, "expected eps^2, a rational >= 0 in lowest terms");
  for (int k = 0; k < 4; ++k)
    if (!(f = next_field(&pos)) || !integer_text(f) || mpz_set_str(q->z[k], f, 10))
      return fail(q, why, EGQ_MALFORMED, "expected the upper plane's four integers U0 U1 U2 H");
  const unsigned np = points(q, g);
  const unsigned long max_facets = 2 * np; /* a hull of V points has at most 2V - 4 triangles */
  if (!index_text(next_field(&pos), max_facets + 1, &count))
    return fail(q, why, EGQ_MALFORMED, "expected the facet count F, at most twice the number of points");
  for (unsigned long k = 0; k < 3 * count; ++k)
    if (!index_text(next_field(&pos), np, &facet[k])) return fail(q, why, EGQ_MALFORMED, "expected a point index below the number of points");
  if (next_field(&pos) || pos) return fail(q, why, EGQ_MALFORMED, "more fields than the line's facet count says");

  /* The upper bound: every point on the closed inner side of U·x = H, H >= 0: eps² <= H²/|U|². */
  for (int j = 0; j < 3; ++j) mpq_set_z(q->nrm[j], q->z[j]);
  mpq_set_z(q->h, q->z[3]);
  dot3(q, q->n2, q->nrm, q->nrm);
  if (!mpq_sgn(q->n2)) return fail(q, why, EGQ_FAILS, "the upper plane's normal is zero");
  if (mpq_sgn(q->h) < 0) return fail(q, why, EGQ_FAILS, "the upper plane's offset H is negative");
  for (unsigned k = 0; k < np; ++k) {
    dot3(q, q->d, q->nrm, q->pt[k]);
    if (mpq_cmp(q->d, q->h) > 0) {
      snprintf(q->msg, sizeof q->msg, "the upper plane does not support the points: point %u is beyond it", k);
      return fail(q, why, EGQ_FAILS, q->msg);
    }
  }
  mpq_mul(q->u, q->h, q->h), mpq_div(q->u, q->u, q->n2); /* U = H²/|U|², kept for the claim */
  if (mpq_cmp(q->u, q->e2) > 0) {
    snprintf(q->msg, sizeof q->msg, "the upper plane is at distance^2 %s > the line's eps^2 %s", brief(q->u), brief(q->e2));
    return fail(q, why, EGQ_FAILS, q->msg);
  }
  /* The lower bound: supporting outward triangles at distance² >= E forming a closed surface. */
  if (mpq_sgn(q->e2) > 0 && count == 0) return fail(q, why, EGQ_FAILS, "eps^2 > 0 but no facets: nothing proves the lower bound");
  unsigned long closest = 0;
  for (unsigned long k = 0; k < count; ++k) {
    mpq_t *a = q->pt[facet[3 * k]], *b = q->pt[facet[3 * k + 1]], *c = q->pt[facet[3 * k + 2]];
    for (int j = 0; j < 3; ++j) mpq_sub(q->a[j], b[j], a[j]), mpq_sub(q->b[j], c[j], a[j]);
    for (int j = 0; j < 3; ++j) /* N = (b - a) x (c - a) */
      mpq_mul(q->nrm[j], q->a[(j + 1) % 3], q->b[(j + 2) % 3]), mpq_mul(q->t, q->a[(j + 2) % 3], q->b[(j + 1) % 3]),
          mpq_sub(q->nrm[j], q->nrm[j], q->t);
    dot3(q, q->n2, q->nrm, q->nrm);
    if (!mpq_sgn(q->n2)) {
      snprintf(q->msg, sizeof q->msg, "facet %lu (points %lu %lu %lu): its points are collinear", k, facet[3 * k],
               facet[3 * k + 1], facet[3 * k + 2]);
      return fail(q, why, EGQ_FAILS, q->msg);
    }
    dot3(q, q->h, q->nrm, a);
    for (unsigned p = 0; p < np; ++p) {
      dot3(q, q->d, q->nrm, q->pt[p]);
      if (mpq_cmp(q->d, q->h) > 0) {
        snprintf(q->msg, sizeof q->msg, "facet %lu (points %lu %lu %lu) is not a supporting plane: point %u is beyond it", k,
                 facet[3 * k], facet[3 * k + 1], facet[3 * k + 2], p);
        return fail(q, why, EGQ_FAILS, q->msg);
      }
    }
    if (mpq_sgn(q->h) <= 0) {
      snprintf(q->msg, sizeof q->msg, "facet %lu (points %lu %lu %lu): its plane passes through or beyond the origin", k,
               facet[3 * k], facet[3 * k + 1], facet[3 * k + 2]);
      return fail(q, why, EGQ_FAILS, q->msg);
    }
    mpq_mul(q->d, q->h, q->h), mpq_div(q->d, q->d, q->n2);
    if (mpq_cmp(q->d, q->e2) < 0) {
      snprintf(q->msg, sizeof q->msg, "facet %lu (points %lu %lu %lu) is at distance^2 %s < the line's eps^2 %s", k,
               facet[3 * k], facet[3 * k + 1], facet[3 * k + 2], brief(q->d), brief(q->e2));
      return fail(q, why, EGQ_FAILS, q->msg);
    }
    if (!k || mpq_cmp(q->d, q->best) < 0) mpq_set(q->best, q->d), closest = k;
  }
  unsigned edges[3 * 2 * MAX_POINTS * 3][2];
  for (unsigned long k = 0; k < 3 * count; ++k) {
    edges[k][0] = (unsigned)facet[k];
    edges[k][1] = (unsigned)facet[k % 3 == 2 ? k - 2 : k + 1];
  }
  qsort(edges, 3 * count, sizeof edges[0], edge_cmp);
  for (unsigned long k = 0; k < 3 * count; ++k) {
    if (k && !edge_cmp(edges[k], edges[k - 1])) {
      snprintf(q->msg, sizeof q->msg, "the directed edge %u->%u is in two facets: the facets are no closed surface",
               edges[k][0], edges[k][1]);
      return fail(q, why, EGQ_FAILS, q->msg);
    }
    const unsigned rev[2] = {edges[k][1], edges[k][0]};
    if (!bsearch(rev, edges, 3 * count, sizeof edges[0], edge_cmp)) {
      snprintf(q->msg, sizeof q->msg, "the edge %u->%u has no reverse %u->%u in another facet: the facets are no closed surface",
               edges[k][0], edges[k][1], rev[0], rev[1]);
      return fail(q, why, EGQ_FAILS, q->msg);
    }
  }
  /* The user's claim against the proved eps² = E. */
  const int c = mpq_cmp(q->e2, q->value);
  if (c < 0 && q->claim != EGQ_AT_MOST) {
    if (count)
      snprintf(q->msg, sizeof q->msg, "proves eps^2 = %s, less than the claimed %s: facet %lu (points %lu %lu %lu) is at distance^2 %s",
               brief(q->e2), brief(q->value), closest, facet[3 * closest], facet[3 * closest + 1],
               facet[3 * closest + 2], brief(q->best));
    else
      snprintf(q->msg, sizeof q->msg, "proves eps^2 = %s, less than the claimed %s: the upper plane passes through the origin",
               brief(q->e2), brief(q->value));
    return fail(q, why, EGQ_FAILS, q->msg);
  }
  if (c > 0 && q->claim != EGQ_AT_LEAST) {
    snprintf(q->msg, sizeof q->msg, "proves eps^2 = %s, more than the claimed %s: the upper plane is at distance^2 %s",
             brief(q->e2), brief(q->value), brief(q->u));
    return fail(q, why, EGQ_FAILS, q->msg);
  }
  return EGQ_HOLDS;
}
