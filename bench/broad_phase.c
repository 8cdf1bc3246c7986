/* broad_phase.c - the cost of beam-against-beam detection against the
 * element count (docs/performance.md, "Contact"): the broad phase of
 * engine/core/contact/broad_phase.c on the boxes of a long coiled rod
 * (a tight helix of n elements whose turns touch: pitch 2 R, coil radius
 * 50 R, element length 10 R, as a rod wound onto a drum in layers), for n
 * from 1k to 32k elements; prints n, microseconds per call, candidate
 * pairs and the exponent of the cost between successive n. A measurement,
 * not a test: `build/bench_broad_phase`. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "engine/core/contact/beam_contact.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Boxes of n elements along a helix: radius 50, pitch 2 per turn (R = 1,
 * so the turns touch), element length 10, padded as beam_contact.c does. */
static void coil_boxes(int n, double *box, int *group) {
  const double rc = 50.0, pitch = 2.0, len = 10.0, R = 1.0;
  const double dphi = len / rc;
  for (int i = 0; i < n; i++) {
    double lo[3] = {INFINITY, INFINITY, INFINITY};
    double hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int s = 0; s < 4; s++) {
      double phi = (i + s / 3.0) * dphi;
      double p[3] = {rc * cos(phi), rc * sin(phi), pitch * phi / (2.0 * M_PI)};
      for (int k = 0; k < 3; k++)
        lo[k] = fmin(lo[k], p[k]), hi[k] = fmax(hi[k], p[k]);
    }
    double ext = fmax(hi[0] - lo[0], fmax(hi[1] - lo[1], hi[2] - lo[2]));
    double pad = 2.0 * R + 0.25 * ext;
    for (int k = 0; k < 3; k++)
      box[6 * i + k] = lo[k] - pad, box[6 * i + 3 + k] = hi[k] + pad;
    group[i] = 0;
  }
}

int main(void) {
  ancf_broad_phase_work W = {0};
  double prev_t = 0.0;
  int prev_n = 0;
  printf("%8s %14s %12s %10s\n", "n", "us per call", "pairs", "exponent");
  for (int n = 1000; n <= 32000; n *= 2) {
    double *box = malloc((size_t)n * 6 * sizeof *box);
    int *group = malloc((size_t)n * sizeof *group);
    if (!box || !group)
      return 1;
    coil_boxes(n, box, group);
    long pairs = ancf_broad_phase(box, group, n, 0, &W); /* warm the work */
    int reps = (int)(2e6 / n) + 3;
    double t0 = now();
    for (int r = 0; r < reps; r++)
      pairs = ancf_broad_phase(box, group, n, 0, &W);
    double t = (now() - t0) / reps;
    if (prev_n)
      printf("%8d %14.1f %12ld %10.3f\n", n, 1e6 * t, pairs,
             log(t / prev_t) / log((double)n / prev_n));
    else
      printf("%8d %14.1f %12ld %10s\n", n, 1e6 * t, pairs, "-");
    prev_t = t, prev_n = n;
    free(box);
    free(group);
  }
  ancf_broad_phase_free(&W);
  return 0;
}
