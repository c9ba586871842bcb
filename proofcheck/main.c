/* exactgrasp-check: the standalone proof checker (docs/verify.md, "verify without trusting
 * exactgrasp"). A strict reader of the canonical text form (docs/formats.md, "Proofs") feeding
 * check_core.c. C and GMP only.
 *
 *   exactgrasp-check [--echo] [--complete] [--triples | --pairs] [--max-input BYTES] CONTACTS PROOF [GRASPS]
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
  fputs("usage: exactgrasp-check [--echo] [--complete] [--triples | --pairs] [--max-input BYTES] CONTACTS PROOF [GRASPS]\n"
        "  --triples (default) / --pairs: what the proof must be about; a proof of the other arity is refused\n"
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

int main(int argc, char **argv) {
  int echo = 0, complete = 0, pos = 0;
  unsigned claimed = 3; /* the arity the user claims: --triples (default) or --pairs */
  const char *path[3] = {NULL, NULL, NULL};
  for (int a = 1; a < argc; ++a) {
    if (!strcmp(argv[a], "--echo")) echo = 1;
    else if (!strcmp(argv[a], "--complete")) complete = 1;
    else if (!strcmp(argv[a], "--triples")) claimed = 3;
    else if (!strcmp(argv[a], "--pairs")) claimed = 2;
    else if (!strcmp(argv[a], "--max-input")) {
      if (++a == argc || !(max_input = size_arg(argv[a]))) return usage();
    } else if (argv[a][0] == '-' && argv[a][1]) return usage();
    else if (pos < 3) path[pos++] = argv[a];
    else return usage();
  }
  if (pos < 2 || (pos == 3 && !complete)) return usage();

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
      char *hash = strchr(gl.buf, '#'), *tok;
      unsigned k = 0;
      if (hash) *hash = 0;
      for (tok = strtok(gl.buf, " \t\r,"); tok; tok = strtok(NULL, " \t\r,")) {
        if (k == arity) die(&gl, "too many indices for a grasp");
        g[k++] = index_of(&gl, tok, n, "expected a contact index in range");
      }
      if (k == 0) continue;
      if (k != arity) die(&gl, "too few indices for a grasp");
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
