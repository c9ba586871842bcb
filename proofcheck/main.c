/* exactgrasp-check: the standalone proof checker (docs/verify.md, "verify without trusting
 * exactgrasp"). A strict reader of the canonical text form (docs/formats.md, "Proofs") feeding
 * check_core.c. C and GMP only.
 *
 *   exactgrasp-check [--echo] [--complete] [--triples | --pairs | --fingers K] [--max-input BYTES] CONTACTS PROOF [GRASPS]
 *
 * The dimension follows from CONTACTS: a canonical spatial contact line (11 or more fields) makes
 * the check spatial (wrenches in R^6, proof header `p6 ARITY N`; run_spatial below), a planar one
 * (6 fields) planar; a proof of the other dimension is refused.
 *
 * What is claimed comes from the user, never from the proof: the arity (--triples, the default, or
 * --pairs) and the contact set (CONTACTS, named in the verdict by its size and SHA-256). A proof
 * whose header states another arity or contact count proves something else and is refused.
 *
 * Exit status: 0 every line holds (and, with --complete, every grasp is proved exactly one way
 * and GRASPS, if given, is exactly the FC set); 1 otherwise, or no line at all without
 * --complete, or a proof of another claim; 2 unreadable or malformed input, or bad usage. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_core.h"
#include "quality_core.h"
#include "spatial_core.h"
#include "sha256.h"

#define MAX_LINE (1u << 20)
#define MAX_SHOWN 100

typedef struct {
  FILE *f;
  const char *name;
  unsigned long line;
  unsigned long long bytes; /* read so far: at most max_input */
  eg_sha256 *digest;        /* if not NULL, every byte read goes into it */
  char *buf, *pos; /* the current line and the next unread field */
  int last_newline_optional; /* grasp lists come from other tools */
} Input;

static unsigned long long max_input = 1ull << 30; /* --max-input, as the other commands' default */

static void die(const Input *in, const char *what) {
  fprintf(stderr, "exactgrasp-check: %s:%lu: %s\n", in->name, in->line, what);
  exit(2);
}

static void open_input(Input *in, const char *name) {
  in->name = name, in->line = 0, in->bytes = 0, in->digest = NULL, in->last_newline_optional = 0;
  in->f = fopen(name, "rb"), in->buf = malloc(MAX_LINE);
  if (!in->f) die(in, strerror(errno));
  if (!in->buf) die(in, "out of memory");
}

/* The next line into in->buf (without its '\n'); 0 at the end of the file. */
static int next_line(Input *in) {
  size_t n = 0;
  int ch;
  ++in->line;
  while ((ch = getc(in->f)) != EOF) {
    if (++in->bytes > max_input) die(in, "the input is larger than --max-input (default 1 GiB)");
    if (in->digest) {
      const unsigned char b = (unsigned char)ch;
      eg_sha256_add(in->digest, &b, 1);
    }
    if (ch == '\n') break;
    if (ch == 0) die(in, "NUL byte");
    if (n + 1 >= MAX_LINE) die(in, "line longer than 1 MiB");
    in->buf[n++] = (char)ch;
  }
  if (ferror(in->f)) die(in, strerror(errno));
  if (ch == EOF && n == 0) return 0;
  if (ch == EOF && !in->last_newline_optional) die(in, "the last line has no newline");
  in->buf[n] = 0, in->pos = in->buf;
  return 1;
}

/* The next field: fields are separated by exactly one space; NULL after the last one. */
static char *field(Input *in) {
  char *f = in->pos, *end;
  if (!f) return NULL;
  end = strchr(f, ' ');
  if (end) *end = 0;
  in->pos = end ? end + 1 : NULL;
  if (!*f) die(in, "empty field (two spaces, or a space at the start or end of the line)");
  return f;
}

static char *need(Input *in, const char *what) {
  char *f = field(in);
  if (!f) die(in, what);
  return f;
}

static void no_more(Input *in) {
  if (field(in)) die(in, "more fields than the line's kind has");
}

/* An integer: -?(0|[1-9][0-9]*), no "-0". */
static void integer(Input *in, const char *s, mpz_t out) {
  const char *d = s + (*s == '-');
  if (!*d || (*d == '0' && (d[1] || d != s)) || strspn(d, "0123456789") != strlen(d))
    die(in, "expected an integer");
  mpz_set_str(out, s, 10);
}

/* A contact index or count: 0|[1-9][0-9]*, below limit. */
static unsigned long index_of(Input *in, const char *s, unsigned long limit, const char *what) {
  if (!*s || (*s == '0' && s[1]) || strspn(s, "0123456789") != strlen(s) || strlen(s) > 9)
    die(in, what);
  unsigned long k = strtoul(s, NULL, 10);
  if (k >= limit) die(in, what);
  return k;
}

/* One line of a grasp list (docs/formats.md "Grasp lists": indices separated by whitespace or
 * commas, '#' comments): 0 for a blank line, else exactly `arity` indices below n into g. */
static int grasp_line(Input *in, unsigned arity, unsigned long n, unsigned long *g) {
  char *hash = strchr(in->buf, '#'), *tok;
  unsigned k = 0;
  if (hash) *hash = 0;
  for (tok = strtok(in->buf, " \t\r,"); tok; tok = strtok(NULL, " \t\r,")) {
    if (k == arity) die(in, "too many indices for a grasp");
    g[k++] = index_of(in, tok, n, "expected a contact index in range");
  }
  if (k == 0) return 0;
  if (k != arity) die(in, "too few indices for a grasp");
  return 1;
}

/* A rational in lowest terms: an integer, or integer/denominator with denominator > 1. */
static void rational(Input *in, char *s, mpq_t out) {
  char *slash = strchr(s, '/');
  if (slash) *slash = 0;
  integer(in, s, mpq_numref(out));
  mpz_set_ui(mpq_denref(out), 1);
  if (!slash) return;
  if (slash[1] == '-') die(in, "expected a positive denominator");
  integer(in, slash + 1, mpq_denref(out));
  if (mpz_cmp_ui(mpq_denref(out), 1) <= 0) die(in, "expected a denominator > 1");
  mpz_t g;
  mpz_init(g), mpz_gcd(g, mpq_numref(out), mpq_denref(out));
  if (mpz_cmp_ui(g, 1)) die(in, "the fraction is not in lowest terms");
  mpz_clear(g);
}

static void ascending(Input *in, const unsigned long *g, size_t m) {
  for (size_t k = 1; k < m; ++k)
    if (g[k] <= g[k - 1]) die(in, "contact indices must be strictly ascending");
}

static int usage(void) {
  fputs("usage: exactgrasp-check [--echo] [--complete] [--triples | --pairs | --fingers K] [--max-input BYTES] CONTACTS PROOF [GRASPS]\n"
        "       exactgrasp-check --quality L1|Linf [--center X Y] [--torque-scale R|max-radius | --torque-scaling S]\n"
        "                        [--normalise normal|edge|none] (--claim-eps2 Q | --at-least-eps2 Q | --at-most-eps2 Q)\n"
        "                        [--triples | --pairs] [--max-input BYTES] CONTACTS CERTIFICATES\n"
        "  --quality: quality certificates (certify --quality); the metric, its parameters and the claim on eps^2\n"
        "  are the user's: a certificate made for others fails\n"
        "  --triples (default) / --pairs: what the proof must be about; a proof of the other arity is refused\n"
        "  --fingers K: grasps of K contacts (2 = --pairs, 3 = --triples; spatial contact sets: 2 to 8)\n"
        "  The dimension is the contact file's: spatial canonical contacts (11+ fields) are checked in R^6\n"
        "  --max-input BYTES: refuse an input file longer than this (suffix K, M, G; default 1G)\n"
        "  A repeated cover (the same normal or contacts) is refused on sight, and so is every cover\n"
        "  after one that fails: only covers that each prove a new grasp are marked.\n",
        stderr);
  return 2;
}

/* --max-input's value: digits with an optional K, M or G (powers of 1024); 0 if malformed. */
static unsigned long long size_arg(const char *s) {
  unsigned long long v = 0;
  if (!*s || strspn(s, "0123456789") == 0 || strspn(s, "0123456789") > 15) return 0;
  for (; *s >= '0' && *s <= '9'; ++s) v = 10 * v + (unsigned long long)(*s - '0');
  if (*s) {
    const char *u = strchr("KMG", *s);
    if (!u || s[1]) return 0;
    v <<= 10 * (unsigned)(u - "KMG" + 1);
  }
  return v;
}

/* ---- spatial proofs (spatial_core.h; docs/formats.md "Spatial proofs") ---- */

/* Whether the contact file's first line is a canonical spatial contact (11 or more fields). */
static int spatial_contacts(const char *name) {
  Input in;
  open_input(&in, name);
  int fields = 0, spatial = 0;
  if (next_line(&in)) {
    while (field(&in)) ++fields;
    spatial = fields >= 11;
  }
  fclose(in.f), free(in.buf);
  return spatial;
}

static const char *grasp_noun(unsigned k) {
  static char buf[40];
  if (k == 2) return "pairs";
  if (k == 3) return "triples";
  if (k == 4) return "quadruples";
  snprintf(buf, sizeof buf, "grasps of %u", k);
  return buf;
}

/* The next k-subset of {0 .. n-1} after g in lexicographic order; 0 after the last. */
static int next_grasp(unsigned long *g, unsigned k, unsigned long n) {
  unsigned i = k;
  while (i > 0 && g[i - 1] == n - k + (i - 1)) --i;
  if (i == 0) return 0;
  ++g[i - 1];
  for (unsigned j = i; j < k; ++j) g[j] = g[j - 1] + 1;
  return 1;
}

/* -1, 0, +1: a before, equal to, after b (lexicographic). */
static int grasp_cmp(const unsigned long *a, const unsigned long *b, unsigned k) {
  for (unsigned i = 0; i < k; ++i)
    if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
  return 0;
}

static unsigned cmp_arity; /* for qsort */
static int grasp_qsort(const void *a, const void *b) { return grasp_cmp(a, b, cmp_arity); }

static void print_grasp(const char *prefix, const unsigned long *g, unsigned k, const char *suffix) {
  printf("%s", prefix);
  for (unsigned i = 0; i < k; ++i) printf("%s%lu", i ? " " : "", g[i]);
  printf("%s", suffix);
}

/* exactgrasp-check on a spatial contact set: the same verdict lines as the planar check. A
 * complete proof lists every grasp exactly once, in lexicographic order (no covers). */
static int run_spatial(const char *const path[3], unsigned claimed, int echo, int complete) {
  static Input pr, ct, gl;
  open_input(&pr, path[1]);
  if (!next_line(&pr)) die(&pr, "expected 'p6 ARITY N'");
  const char *h = need(&pr, "expected 'p6 ARITY N'");
  const int planar_header = !strcmp(h, "p");
  if (!planar_header && strcmp(h, "p6")) die(&pr, "expected 'p6 ARITY N'");
  const unsigned arity = (unsigned)index_of(&pr, need(&pr, "expected the arity"), 9, "expected arity 1 to 8");
  const unsigned long n = index_of(&pr, need(&pr, "expected the number of contacts"), 1ul << 20, "expected N < 2^20");
  no_more(&pr);
  if (arity < 1) die(&pr, "expected arity 1 to 8");
  const int refused = planar_header || arity != claimed;
  static egs *c;
  c = egs_new(n, arity);
  if (!c) die(&pr, "out of memory");
  if (echo) printf("p6 %u %lu\n", arity, n);

  static eg_sha256 digest_state;
  eg_sha256_init(&digest_state);
  open_input(&ct, path[0]);
  ct.digest = &digest_state;
  static mpq_t q[7];
  static mpq_t *e;
  static unsigned long e_cap;
  for (int k = 0; k < 7; ++k) mpq_init(q[k]);
  for (unsigned long i = 0; next_line(&ct); ++i) {
    if (i >= n) die(&ct, "more contacts than the proof's header says");
    for (int k = 0; k < 7; ++k) rational(&ct, need(&ct, "expected x y z nx ny nz gamma m edges..."), q[k]);
    const unsigned long m = index_of(&ct, need(&ct, "expected the edge count m"), 1ul << 16, "expected an edge count below 65536");
    if (3 * m > e_cap) {
      e = realloc(e, 3 * m * sizeof *e);
      if (!e) die(&ct, "out of memory");
      for (unsigned long k = e_cap; k < 3 * m; ++k) mpq_init(e[k]);
      e_cap = 3 * m;
    }
    for (unsigned long k = 0; k < 3 * m; ++k) rational(&ct, need(&ct, "expected 3 numbers per edge"), e[k]);
    no_more(&ct);
    const char *why = egs_contact(c, i, q[0], m, e[0]);
    if (why) die(&ct, why);
    if (echo) {
      gmp_printf("contact %lu: p %Qd %Qd %Qd n %Qd %Qd %Qd gamma %Qd", i, q[0], q[1], q[2], q[3], q[4], q[5], q[6]);
      for (unsigned long k = 0; k < egs_generators(c, i); ++k) {
        const mpz_t *w = egs_wrench(c, i, k);
        gmp_printf(" w_%lu_%lu %Zd %Zd %Zd %Zd %Zd %Zd", i, k, w[0], w[1], w[2], w[3], w[4], w[5]);
      }
      putchar('\n');
    }
    if (i + 1 < n) continue;
    if (next_line(&ct)) die(&ct, "more contacts than the proof's header says");
    break;
  }
  if (ct.line <= n) die(&ct, "fewer contacts than the proof's header says");
  char digest[65], about[200];
  eg_sha256_hex(&digest_state, digest);
  snprintf(about, sizeof about, " %s of %lu spatial contacts, sha256 %s", grasp_noun(claimed), n, digest);
  if (refused) {
    if (planar_header)
      printf("refused: the proof is about planar grasps (header 'p %u %lu'), but the contact set is spatial\n", arity, n);
    else
      printf("refused: the proof is about %s (header 'p6 %u %lu'), but %s are claimed\n", grasp_noun(arity), arity, n,
             grasp_noun(claimed));
    printf("about%s\n", about);
    return 1;
  }

  unsigned long g[8], basis[6], expect[8], missing[8];
  int have_missing = 0, exhausted = n < arity;
  for (unsigned k = 0; k < arity; ++k) expect[k] = k;
  static mpz_t *z;
  static unsigned long z_cap;
  static unsigned long *fc_list;
  unsigned long long fc_n = 0, fc_cap = 0, lines = 0, fails = 0, fc_count = 0, not_fc_count = 0;
  while (next_line(&pr)) {
    if (!pr.buf[0]) die(&pr, "empty line");
    const char *kind = need(&pr, "empty line"), *why;
    ++lines;
    unsigned long total = 0;
    int is_fc = 0;
    if (!strcmp(kind, "f")) { /* f g.. basis(6) lambda.. */
      for (unsigned k = 0; k < arity; ++k) g[k] = index_of(&pr, need(&pr, "expected a contact"), n, "contact index out of range");
      ascending(&pr, g, arity);
      total = egs_grasp_wrenches(c, g);
      for (int k = 0; k < 6; ++k) basis[k] = index_of(&pr, need(&pr, "expected a basis position"), total, "basis position out of range");
      if (total > z_cap) {
        z = realloc(z, total * sizeof *z);
        if (!z) die(&pr, "out of memory");
        for (unsigned long k = z_cap; k < total; ++k) mpz_init(z[k]);
        z_cap = total;
      }
      for (unsigned long k = 0; k < total; ++k) integer(&pr, need(&pr, "expected a lambda per wrench"), z[k]);
      no_more(&pr);
      why = egs_fc(c, g, basis, z[0], complete);
      is_fc = 1;
      if (echo) {
        print_grasp("f ", g, arity, "");
        printf(" %lu %lu %lu %lu %lu %lu", basis[0], basis[1], basis[2], basis[3], basis[4], basis[5]);
        for (unsigned long k = 0; k < total; ++k) gmp_printf(" %Zd", z[k]);
        putchar('\n');
      }
    } else if (!strcmp(kind, "n")) { /* n v(6) g.. */
      if (z_cap < 6) {
        z = realloc(z, 6 * sizeof *z);
        if (!z) die(&pr, "out of memory");
        for (unsigned long k = z_cap; k < 6; ++k) mpz_init(z[k]);
        z_cap = 6;
      }
      for (int k = 0; k < 6; ++k) integer(&pr, need(&pr, "expected the normal's six components"), z[k]);
      for (unsigned k = 0; k < arity; ++k) g[k] = index_of(&pr, need(&pr, "expected a contact"), n, "contact index out of range");
      ascending(&pr, g, arity);
      no_more(&pr);
      why = egs_not_fc(c, z[0], g);
      if (echo) {
        gmp_printf("n %Zd %Zd %Zd %Zd %Zd %Zd", z[0], z[1], z[2], z[3], z[4], z[5]);
        print_grasp(" ", g, arity, "\n");
      }
    } else {
      die(&pr, "expected a line of kind f or n");
    }
    if (!why && complete) { /* every grasp once, in lexicographic order */
      const int order = exhausted ? -1 : grasp_cmp(g, expect, arity);
      if (order < 0) why = "the grasp is proved again or out of order (a complete spatial proof lists every grasp once, in lexicographic order)";
      else {
        if (order > 0 && !have_missing) memcpy(missing, expect, sizeof missing), have_missing = 1;
        memcpy(expect, g, sizeof expect);
        exhausted = !next_grasp(expect, arity, n);
      }
    }
    if (why) {
      if (++fails <= MAX_SHOWN) printf("fails line %lu: %s\n", pr.line, why);
      continue;
    }
    if (is_fc) {
      ++fc_count;
      if (fc_n == fc_cap) {
        fc_cap = fc_cap ? 2 * fc_cap : 64;
        fc_list = realloc(fc_list, fc_cap * arity * sizeof *fc_list);
        if (!fc_list) die(&pr, "out of memory");
      }
      memcpy(fc_list + fc_n * arity, g, arity * sizeof *g);
      ++fc_n;
    } else {
      ++not_fc_count;
    }
  }
  if (fails > MAX_SHOWN) printf("... and %llu more failures\n", fails - MAX_SHOWN);
  printf("certificates %llu hold %llu fail %llu\n", lines, lines - fails, fails);
  if (!complete) {
    if (lines == 0) printf("no certificates: nothing is proved\n");
    printf("about%s\n", about);
    return fails || lines == 0 ? 1 : 0;
  }
  if (!exhausted && !have_missing) memcpy(missing, expect, sizeof missing), have_missing = 1;
  const char *list_problem = NULL;
  static char list_msg[200];
  if (path[2] && !have_missing) {
    static unsigned long *listed; /* static: what main allocates lives until exit */
    unsigned long long ln = 0, lcap = 0;
    open_input(&gl, path[2]);
    gl.last_newline_optional = 1;
    while (next_line(&gl)) {
      if (!grasp_line(&gl, arity, n, g)) continue;
      for (unsigned a = 1; a < arity; ++a) /* sort the line's indices */
        for (unsigned b = a; b > 0 && g[b - 1] > g[b]; --b) {
          const unsigned long t = g[b];
          g[b] = g[b - 1], g[b - 1] = t;
        }
      for (unsigned a = 1; a < arity; ++a)
        if (g[a] == g[a - 1]) die(&gl, "a contact is repeated in the grasp");
      if (ln == lcap) {
        lcap = lcap ? 2 * lcap : 64;
        listed = realloc(listed, lcap * arity * sizeof *listed);
        if (!listed) die(&gl, "out of memory");
      }
      memcpy(listed + ln * arity, g, arity * sizeof *g);
      ++ln;
    }
    cmp_arity = arity;
    if (ln) qsort(listed, ln, arity * sizeof *listed, grasp_qsort);
    unsigned long long a = 0, b = 0;
    while (!list_problem && (a < ln || b < fc_n)) {
      const int o = a == ln ? 1 : b == fc_n ? -1 : grasp_cmp(listed + a * arity, fc_list + b * arity, arity);
      const unsigned long *x = o <= 0 ? listed + a * arity : fc_list + b * arity;
      int len = 0;
      for (unsigned k = 0; k < arity; ++k) len += snprintf(list_msg + len, sizeof list_msg - (size_t)len, "%s%lu", k ? " " : "", x[k]);
      if (o == 0 && a + 1 < ln && !grasp_cmp(listed + a * arity, listed + (a + 1) * arity, arity))
        snprintf(list_msg + len, sizeof list_msg - (size_t)len, " is listed twice"), list_problem = list_msg;
      else if (o < 0) snprintf(list_msg + len, sizeof list_msg - (size_t)len, " is listed but proved not FC"), list_problem = list_msg;
      else if (o > 0) snprintf(list_msg + len, sizeof list_msg - (size_t)len, " is proved FC but not listed"), list_problem = list_msg;
      if (o <= 0) ++a;
      if (o >= 0) ++b;
    }
  }
  unsigned long long all = 1; /* C(n, arity) */
  for (unsigned k = 0; k < arity; ++k) all = n < arity ? 0 : all * (n - k) / (k + 1);
  printf("grasps %llu proved fc %llu not-fc %llu\n", all, fc_count, not_fc_count);
  if (have_missing) {
    print_grasp("incomplete: grasp ", missing, arity, " is not proved (no line proves it FC or not FC)");
    printf(" (about%s)\n", about);
  } else if (list_problem) printf("incomplete: grasp %s (about%s)\n", list_problem, about);
  else if (fails) printf("not a proof: %llu of its lines fail (about%s)\n", fails, about);
  else printf("complete%s (about%s)\n", path[2] ? ": the grasp list is exactly the FC set" : "", about);
  return fails || have_missing || list_problem ? 1 : 0;
}

/* ---- quality certificates (quality_core.h; docs/formats.md "Quality certificates") ---- */

/* A command-line rational: an integer, a fraction a/b (b != 0) or a decimal d.ddd; 0 if malformed. */
static int cli_rational(const char *s, mpq_t out) {
  const char *dot = strchr(s, '.'), *d = s + (*s == '-');
  if (!dot) {
    if (!*d || strspn(d, "0123456789/") != strlen(d) || strlen(s) > 10000 || mpq_set_str(out, s, 10) ||
        !mpz_sgn(mpq_denref(out)))
      return 0;
    mpq_canonicalize(out);
    return 1;
  }
  const size_t whole = (size_t)(dot - d), frac = strlen(dot + 1);
  if (whole + frac == 0 || strspn(d, "0123456789") != whole || strspn(dot + 1, "0123456789") != frac || whole + frac > 10000)
    return 0;
  char *digits = malloc(whole + frac + 2);
  if (!digits) return 0;
  snprintf(digits, whole + frac + 2, "%.*s%s", (int)whole, d, dot + 1);
  mpz_set_str(mpq_numref(out), digits, 10);
  mpz_ui_pow_ui(mpq_denref(out), 10, (unsigned long)frac);
  free(digits);
  mpq_canonicalize(out);
  if (*s == '-') mpq_neg(out, out);
  return 1;
}

typedef struct {
  int metric, normalise, max_radius, claim, have_claim;
  mpq_t cx, cy, rho, value;
} quality_args;

/* The check of quality certificates: the parameters and the claim from the command line, the
 * points from CONTACTS, every `e` line through quality_core.c. */
static int run_quality(const char *const path[3], unsigned claimed, quality_args *qa) {
  static Input pr, ct;
  open_input(&pr, path[1]);
  if (!next_line(&pr)) die(&pr, "expected 'q ARITY N METRIC CX CY RHO NORM'");
  static char header[MAX_LINE];
  snprintf(header, sizeof header, "%s", pr.buf);
  if (strcmp(need(&pr, "expected 'q ARITY N METRIC CX CY RHO NORM'"), "q"))
    die(&pr, "expected 'q ARITY N METRIC CX CY RHO NORM' (a quality certificate: certify --quality)");
  const unsigned arity = (unsigned)index_of(&pr, need(&pr, "expected the arity"), 4, "expected arity 2 or 3");
  const unsigned long n = index_of(&pr, need(&pr, "expected the number of contacts"), 1ul << 20, "expected N < 2^20");
  if (arity < 2) die(&pr, "expected arity 2 or 3");
  static egq *q;
  q = egq_new(n, claimed, qa->metric, qa->normalise, qa->cx, qa->cy, qa->rho, qa->max_radius, qa->claim, qa->value);
  static egc *valid; /* the FC checker's contact rules (nonzero edges, not opposite), as for proofs */
  valid = egc_new(n, 2, 0);
  if (!q || !valid) die(&pr, "out of memory");
  static mpq_t c6[6];
  for (int k = 0; k < 6; ++k) mpq_init(c6[k]);
  static eg_sha256 digest_state;
  eg_sha256_init(&digest_state);
  open_input(&ct, path[0]);
  ct.digest = &digest_state;
  unsigned long i = 0;
  for (; next_line(&ct); ++i) {
    if (i >= n) die(&ct, "more contacts than the certificates' header says");
    for (int k = 0; k < 6; ++k) rational(&ct, need(&ct, "expected x y lx ly rx ry"), c6[k]);
    no_more(&ct);
    const char *why = egc_contact(valid, i, c6[0]);
    if (why) die(&ct, why);
    egq_contact(q, i, c6[0]);
  }
  if (i < n) die(&ct, "fewer contacts than the certificates' header says");
  char digest[65];
  eg_sha256_hex(&digest_state, digest);
  const char *unready = egq_ready(q);
  if (unready) die(&ct, unready);
  char *claim = egq_claim_text(q), *want = egq_header(q);
  if (strcmp(header, want)) {
    printf("refused: the certificates are for '%.200s', but '%.200s' is claimed\n", header, want);
    printf("about %s of %s of %lu contacts, sha256 %s\n", claim, claimed == 2 ? "pairs" : "triples", n, digest);
    free(claim), free(want);
    return 1;
  }
  free(want);
  unsigned long long lines = 0, fails = 0;
  while (next_line(&pr)) {
    const char *why;
    if (strncmp(pr.buf, "e ", 2)) die(&pr, "expected a line of kind e");
    ++lines;
    const int r = egq_line(q, pr.buf + 2, &why);
    if (r == EGQ_MALFORMED || r == EGQ_UNUSABLE) die(&pr, why);
    if (r == EGQ_FAILS && ++fails <= MAX_SHOWN) printf("fails line %lu: %s\n", pr.line, why);
  }
  if (fails > MAX_SHOWN) printf("... and %llu more failures\n", fails - MAX_SHOWN);
  printf("certificates %llu hold %llu fail %llu\n", lines, lines - fails, fails);
  if (lines == 0) printf("no certificates: nothing is proved\n");
  printf("about %s of %s of %lu contacts, sha256 %s\n", claim, claimed == 2 ? "pairs" : "triples", n, digest);
  free(claim);
  return fails || lines == 0 ? 1 : 0;
}

int main(int argc, char **argv) {
  int echo = 0, complete = 0, pos = 0;
  unsigned claimed = 3; /* the arity the user claims: --triples (default) or --pairs */
  const char *path[3] = {NULL, NULL, NULL};
  static quality_args qa; /* --quality and its parameters */
  int quality = 0, scale_given = 0;
  mpq_inits(qa.cx, qa.cy, qa.rho, qa.value, NULL);
  mpq_set_ui(qa.rho, 1, 1), qa.normalise = EGQ_NORMAL;
  for (int a = 1; a < argc; ++a) {
    if (!strcmp(argv[a], "--quality")) {
      if (++a == argc || (strcmp(argv[a], "L1") && strcmp(argv[a], "Linf"))) return usage();
      quality = 1, qa.metric = strcmp(argv[a], "L1") ? EGQ_LINF : EGQ_L1;
    } else if (!strcmp(argv[a], "--center")) {
      if (a + 2 >= argc || !cli_rational(argv[a + 1], qa.cx) || !cli_rational(argv[a + 2], qa.cy)) return usage();
      a += 2;
    } else if (!strcmp(argv[a], "--torque-scale") || !strcmp(argv[a], "--torque-scaling")) {
      const int scaling = !strcmp(argv[a], "--torque-scaling");
      if (scale_given++ || ++a == argc) return usage();
      if (!scaling && !strcmp(argv[a], "max-radius")) qa.max_radius = 1;
      else if (!cli_rational(argv[a], qa.rho) || mpq_sgn(qa.rho) <= 0) return usage();
      else if (scaling) mpq_inv(qa.rho, qa.rho);
    } else if (!strcmp(argv[a], "--normalise")) {
      if (++a == argc) return usage();
      if (!strcmp(argv[a], "normal")) qa.normalise = EGQ_NORMAL;
      else if (!strcmp(argv[a], "edge")) qa.normalise = EGQ_EDGE;
      else if (!strcmp(argv[a], "none")) qa.normalise = EGQ_NONE;
      else return usage();
    } else if (!strcmp(argv[a], "--claim-eps2") || !strcmp(argv[a], "--at-least-eps2") || !strcmp(argv[a], "--at-most-eps2")) {
      qa.claim = argv[a][2] == 'c' ? EGQ_EQUAL : argv[a][5] == 'l' ? EGQ_AT_LEAST : EGQ_AT_MOST;
      if (qa.have_claim++ || ++a == argc || !cli_rational(argv[a], qa.value) || mpq_sgn(qa.value) < 0) return usage();
    } else if (!strcmp(argv[a], "--echo")) echo = 1;
    else if (!strcmp(argv[a], "--complete")) complete = 1;
    else if (!strcmp(argv[a], "--triples")) claimed = 3;
    else if (!strcmp(argv[a], "--pairs")) claimed = 2;
    else if (!strcmp(argv[a], "--fingers")) {
      if (++a == argc || strlen(argv[a]) != 1 || argv[a][0] < '2' || argv[a][0] > '8') return usage();
      claimed = (unsigned)(argv[a][0] - '0');
    }
    else if (!strcmp(argv[a], "--max-input")) {
      if (++a == argc || !(max_input = size_arg(argv[a]))) return usage();
    } else if (argv[a][0] == '-' && argv[a][1]) return usage();
    else if (pos < 3) path[pos++] = argv[a];
    else return usage();
  }
  if (pos < 2 || (pos == 3 && !complete)) return usage();
  if (quality || qa.have_claim) { /* quality certificates: a metric and a claim, planar, no complete proof */
    if (!quality || !qa.have_claim || complete || echo || pos != 2 || claimed > 3) return usage();
    if (spatial_contacts(path[0])) {
      fputs("exactgrasp-check: --quality: quality certificates are planar; the contact set is spatial\n", stderr);
      return 2;
    }
    return run_quality(path, claimed, &qa);
  }
  if (spatial_contacts(path[0])) return run_spatial(path, claimed, echo, complete);
  if (claimed > 3) {
    fputs("exactgrasp-check: --fingers above 3 needs a spatial contact set\n", stderr);
    return 2;
  }

  static Input pr, ct, gl; /* static: what main allocates lives until exit */
  open_input(&pr, path[1]);
  if (!next_line(&pr) || strcmp(need(&pr, "expected 'p ARITY N'"), "p")) die(&pr, "expected 'p ARITY N'");
  const unsigned arity = (unsigned)index_of(&pr, need(&pr, "expected the arity"), 4, "expected arity 2 or 3");
  const unsigned long n = index_of(&pr, need(&pr, "expected the number of contacts"), 1ul << 20, "expected N < 2^20");
  no_more(&pr);
  if (arity < 2) die(&pr, "expected arity 2 or 3");
  /* A proof of the other arity is refused, after the contact file is read: the refusal, like
   * every verdict, ends with what it is about (no grasp table is allocated for it). */
  const int refused = arity != claimed;
  static egc *c;
  c = egc_new(n, arity, complete && !refused);
  if (!c && complete) {
    char why[160];
    snprintf(why, sizeof why, "a complete proof of %lu contacts needs one byte per grasp of %u: no memory for that", n, arity);
    die(&pr, why);
  }
  if (!c) die(&pr, "out of memory");
  if (echo) printf("p %u %lu\n", arity, n);

  static mpq_t q[6];
  for (int k = 0; k < 6; ++k) mpq_init(q[k]);
  static eg_sha256 contacts_digest;
  eg_sha256_init(&contacts_digest);
  open_input(&ct, path[0]);
  ct.digest = &contacts_digest;
  for (unsigned long i = 0; next_line(&ct); ++i) {
    if (i >= n) die(&ct, "more contacts than the proof's header says");
    for (int k = 0; k < 6; ++k) rational(&ct, need(&ct, "expected x y lx ly rx ry"), q[k]);
    no_more(&ct);
    const char *why = egc_contact(c, i, q[0]);
    if (why) die(&ct, why);
    if (echo) {
      gmp_printf("contact %lu: p %Qd %Qd left %Qd %Qd right %Qd %Qd", i, q[0], q[1], q[2], q[3], q[4], q[5]);
      for (int e = 0; e < 2; ++e) {
        const mpz_t *w = egc_wrench(c, 2 * i + e);
        gmp_printf(" w_%lu%c %Zd %Zd %Zd", i, e ? 'r' : 'l', w[0], w[1], w[2]);
      }
      putchar('\n');
    }
    if (i + 1 < n) continue;
    if (next_line(&ct)) die(&ct, "more contacts than the proof's header says");
    break;
  }
  if (ct.line <= n) die(&ct, "fewer contacts than the proof's header says");
  char digest[65];
  eg_sha256_hex(&contacts_digest, digest);
  /* What the verdict is about, from the user's side: the claimed arity and the contact file read. */
  char about[160];
  snprintf(about, sizeof about, " %s of %lu contacts, sha256 %s", claimed == 2 ? "pairs" : "triples", n, digest);
  if (refused) {
    printf("refused: the proof is about %s (header 'p %u %lu'), but %s are claimed (%s)\n",
           arity == 2 ? "pairs" : "triples", arity, n, claimed == 2 ? "pairs" : "triples",
           claimed == 2 ? "--pairs" : "--triples, the default; --pairs for pairs");
    printf("about%s\n", about);
    return 1;
  }

  static mpz_t z[9];
  for (int k = 0; k < 9; ++k) mpz_init(z[k]);
  static unsigned long *cover;
  unsigned long g[3], basis[3];
  cover = malloc((n + 1) * sizeof *cover);
  if (!cover) die(&pr, "out of memory");
  unsigned long long lines = 0, fails = 0;
  while (next_line(&pr)) {
    if (!pr.buf[0]) die(&pr, "empty line");
    const char *kind = need(&pr, "empty line"), *why;
    ++lines;
    if (!strcmp(kind, "f")) { /* f g.. basis.. lambda.. */
      for (unsigned k = 0; k < arity; ++k) g[k] = index_of(&pr, need(&pr, "expected a contact"), n, "contact index out of range");
      ascending(&pr, g, arity);
      for (int k = 0; k < 3; ++k) basis[k] = index_of(&pr, need(&pr, "expected a basis position"), 2 * arity, "basis position out of range");
      for (unsigned k = 0; k < 2 * arity; ++k) integer(&pr, need(&pr, "expected a lambda per wrench"), z[k]);
      no_more(&pr);
      why = egc_fc(c, g, basis, z[0]);
      if (echo) {
        printf("f");
        for (unsigned k = 0; k < arity; ++k) printf(" %lu", g[k]);
        printf(" %lu %lu %lu", basis[0], basis[1], basis[2]);
        for (unsigned k = 0; k < 2 * arity; ++k) gmp_printf(" %Zd", z[k]);
        putchar('\n');
      }
    } else if (!strcmp(kind, "n") || !strcmp(kind, "s")) { /* n v g.. | s v M c.. */
      for (int k = 0; k < 3; ++k) integer(&pr, need(&pr, "expected the normal's three components"), z[k]);
      size_t m = arity;
      if (*kind == 's') m = index_of(&pr, need(&pr, "expected the number of contacts"), n + 1, "the count exceeds N");
      for (size_t k = 0; k < m; ++k) cover[k] = index_of(&pr, need(&pr, "expected a contact"), n, "contact index out of range");
      ascending(&pr, cover, m);
      no_more(&pr);
      why = egc_not_fc(c, z[0], cover, m, *kind == 's');
      if (echo) {
        gmp_printf("%s %Zd %Zd %Zd", kind, z[0], z[1], z[2]);
        if (*kind == 's') printf(" %zu", m);
        for (size_t k = 0; k < m; ++k) printf(" %lu", cover[k]);
        putchar('\n');
      }
    } else {
      die(&pr, "expected a line of kind f, n or s");
    }
    if (why && ++fails <= MAX_SHOWN) printf("fails line %lu: %s\n", pr.line, why);
  }
  if (fails > MAX_SHOWN) printf("... and %llu more failures\n", fails - MAX_SHOWN);
  printf("certificates %llu hold %llu fail %llu\n", lines, lines - fails, fails);
  if (!complete) {
    if (lines == 0) printf("no certificates: nothing is proved\n");
    printf("about%s\n", about); /* the last line: what the verdict is about */
    return fails || lines == 0 ? 1 : 0;
  }
  if (path[2]) {
    open_input(&gl, path[2]);
    gl.last_newline_optional = 1;
    while (next_line(&gl)) { /* the grasp-list grammar: whitespace or commas, '#' comments */
      if (!grasp_line(&gl, arity, n, g)) continue;
      const char *why = egc_listed(c, g);
      if (why) {
        printf("incomplete: grasp list line %lu: %s (about%s)\n", gl.line, why, about);
        return 1;
      }
    }
  }
  const char *why = egc_finish(c, path[2] != NULL);
  unsigned long long all, fc, not_fc;
  egc_counts(c, &all, &fc, &not_fc);
  printf("grasps %llu proved fc %llu not-fc %llu\n", all, fc, not_fc);
  /* A failing line makes the proof no proof, even if the lines that hold prove every grasp. */
  if (why) printf("incomplete: %s (about%s)\n", why, about);
  else if (fails) printf("not a proof: %llu of its lines fail (about%s)\n", fails, about);
  else printf("complete%s (about%s)\n", path[2] ? ": the grasp list is exactly the FC set" : "", about);
  return fails || why ? 1 : 0;
}
