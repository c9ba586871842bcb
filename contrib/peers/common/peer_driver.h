/* peer_driver.h: the main loop of the C and C++ adapters of contrib/peers (docs/suite.md
 * "Scorecards"). It reads the contacts that peer_input.py prints ("x y nx ny mu" per line) from
 * stdin, asks the tool's test `fc` about every triple (or pair: PEER_ARITY 2) of contacts, i < j
 * < k, and prints the grasps it calls force closure, 0-based, one per line: the grasp list
 * `exactgrasp suite run --against` reads. While the tool runs, its own stdout goes to stderr (a
 * library that prints would otherwise corrupt the list). Bad input: exit 2 with the line named. */
#ifndef PEER_DRIVER_H
#define PEER_DRIVER_H

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

/* The tool's test on k contacts (positions, inward unit normals, friction coefficients): nonzero
 * for force closure. The arrays may be changed by the tool (Move3D normalises in place). */
typedef int (*peer_fc_test)(double (*p)[2], double (*n)[2], double* mu, unsigned k);

/* The tool's answer on the contacts g[0 .. arity-1] of c (rows "x y nx ny mu"), copied first. */
static int peer_test(peer_fc_test fc, double (*c)[5], const unsigned* g, unsigned arity) {
  double p[3][2], n[3][2], mu[3];
  for (unsigned a = 0; a < arity; ++a) {
    p[a][0] = c[g[a]][0], p[a][1] = c[g[a]][1], n[a][0] = c[g[a]][2], n[a][1] = c[g[a]][3], mu[a] = c[g[a]][4];
  }
  return fc(p, n, mu, arity);
}

/* Reads the contacts from stdin, tests every grasp of `arity` contacts, prints the FC ones. */
static int peer_run(peer_fc_test fc, unsigned arity) {
  size_t cap = 64, count = 0;
  double(*c)[5] = (double(*)[5])malloc(cap * sizeof *c);
  char line[1024];
  for (unsigned number = 1; fgets(line, sizeof line, stdin); ++number) {
    if (count == cap) c = (double(*)[5])realloc(c, (cap *= 2) * sizeof *c);
    if (sscanf(line, "%lf %lf %lf %lf %lf", &c[count][0], &c[count][1], &c[count][2], &c[count][3], &c[count][4]) != 5) {
      fprintf(stderr, "peer driver: stdin line %u: expected 'x y nx ny mu' (peer_input.py's output)\n", number);
      return 2;
    }
    ++count;
  }
  fflush(stdout);
  const int out = dup(1); /* the list goes here; the tool's own prints go to stderr */
  dup2(2, 1);
  FILE* list = fdopen(out, "w");
  for (unsigned i = 0; i < count; ++i)
    for (unsigned j = i + 1; j < count; ++j) {
      if (arity == 2) {
        const unsigned g[2] = {i, j};
        if (peer_test(fc, c, g, 2)) fprintf(list, "%u %u\n", i, j);
        fflush(list); /* what was found stays found if the tool aborts on a later grasp */
        continue;
      }
      for (unsigned k = j + 1; k < count; ++k) {
        const unsigned g[3] = {i, j, k};
        if (peer_test(fc, c, g, 3)) fprintf(list, "%u %u %u\n", i, j, k);
        fflush(list);
      }
    }
  fclose(list);
  free(c);
  return 0;
}

#endif
