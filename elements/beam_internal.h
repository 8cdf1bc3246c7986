/* beam_internal.h - what the two files of the spatial curved beam element
 * share (private to elements/beam.c, the paper kernels, the reference data
 * and the ops table, and elements/beam_exact.c, the `bending: exact`
 * kernels): sizes and tolerances, the per-element reference data, the state
 * at a quadrature point, the interpolation of e and the curvature measure
 * of Eq. (53), and the entry points of the exact-rod kernels. The element
 * itself (equations, choices, limits) is described in beam.c. */
#ifndef ANCF_BEAM_INTERNAL_H
#define ANCF_BEAM_INTERNAL_H

#include "elements/dense.h"
#include "elements/element.h"

#define BEAM_NODES 2
#define BEAM_NDOF 12
#define BEAM_MAX_GAUSS_POINTS 20
#define BEAM_DEFAULT_GAUSS_POINTS 5
#define BEAM_ARC_GAUSS_POINTS 20       /* rule for l, mass and gravity     */
#define BEAM_LENGTH_TOLERANCE 1e-14    /* relative, fixed point for l      */
#define BEAM_LENGTH_MAX_ITERATIONS 100
#define BEAM_STRAIGHT_THRESHOLD 1e-8   /* kbar0 / |r0_xi| below: straight */
#define BEAM_REGULARISATION 1e-6       /* delta / kbar0                    */
#define BEAM_MIN_TANGENT 1e-10         /* |r0_xi| / l below: degenerate    */
#define BEAM_TANGENT_SAMPLES 64        /* intervals for the fold check     */

/* Reference data at one quadrature point of the stiffness rule. */
typedef struct beam_point {
  double dshape[4];        /* Theta_c = dS_c/dxi (S2, S4 include l)        */
  double d2shape[4];       /* Lambda_c = d^2 S_c/dxi^2                      */
  double ref_metric;       /* R0 = r0_xi . r0_xi = |r0_xi|^2                */
  double inv_ref_metric;   /* 1 / R0                                        */
  double axial_weight;     /* EA w |r0_xi|        (Eq. (8), dl = |r0_xi| dxi) */
  double bending_weight;   /* EI w / (2 |r0_xi|^3)              (Eq. (18)) */
  double ref_kappa_sq;     /* kbar0^2 (0 at a straight point)               */
  double ref_kappa_reg;    /* sqrt(kbar0^2 + delta^2)                       */
  double delta_sq;         /* delta^2 = (1e-6 kbar0)^2                      */
  int curved;              /* 0: straight reference point, kbar0 = 0        */
} beam_point;

/* Per-element reference data (ancf_beam_element.data_size bytes). */
typedef struct beam_data {
  int npoints;                              /* stiffness Gauss points      */
  double length;                            /* reference arc length l      */
  double ref_coords[BEAM_NDOF];             /* e0, for beam_strains at any xi */
  double axial_stiffness;                   /* EA                          */
  double bending_stiffness;                 /* EI                          */
  double mass_coef[16];                     /* rho A Int S_c S_d dl, [c+4d] */
  double gravity_coef[4];                   /* rho A Int S_c dl            */
  int bending_exact;                        /* 0: Eq. (19); 1: Reissner rod */
  beam_point point[BEAM_MAX_GAUSS_POINTS];
} beam_data;

/* State at one quadrature point of the current configuration. */
typedef struct beam_point_state {
  double tangent[3];   /* a = r_xi                                  */
  double normal[3];    /* q = r_xixi - (N/R) r_xi                   */
  double metric;       /* R = a.a                                   */
  double ratio;        /* N/R, N = a . r_xixi                       */
  double strain;       /* eps, Eq. (6)                               */
  double phi;          /* bending density / bending_weight           */
  double dphi;         /* d phi / d(kbar^2)                          */
  double d2phi;        /* d^2 phi / d(kbar^2)^2                      */
} beam_point_state;

/* v = sum_c coef_c e_c over the four 3-blocks of e. */
ANCF_INLINE void beam_interpolate(const double coef[4], const double *e,
                                    double v[3]) {
  for (int k = 0; k < 3; ++k)
    v[k] = coef[0] * e[k] + coef[1] * e[3 + k] + coef[2] * e[6 + k] +
           coef[3] * e[9 + k];
}

/* Eq. (53): kbar^2 = b.b - (a.b)^2/(a.a) = q.q with q = b - (N/R) a.
 * Returns kbar^2; fills R, N/R and q (not finite if R = 0: callers check R). */
ANCF_INLINE double beam_curvature_sq(const double a[3], const double b[3],
                                       double *metric, double *ratio,
                                       double q[3]) {
  double R = ancf_dot3(a, a);
  double rho = ancf_dot3(a, b) / R;
  for (int k = 0; k < 3; ++k) q[k] = b[k] - rho * a[k];
  *metric = R;
  *ratio = rho;
  return ancf_dot3(q, q);
}

/* ---- bending: exact (beam_exact.c; Reissner's extensible rod) ----------
 * The kernels of bending_exact = 1, selected at the top of the paper
 * kernels of beam.c (energy, elastic force, Jacobian, strain measures); same
 * contracts as the element ops they serve. */
int ancf_beam_exact_energy(const beam_data *d, const double *e, double *U);
int ancf_beam_exact_force(const beam_data *d, const double *e, double *f);
int ancf_beam_exact_jacobian(const beam_data *d, const double *e, double *f,
                             double *K);
/* The strain measures of beam_strains at the reference point pt (weight 1,
 * |r0_xi| = jac): out = [|r'| - 1, kappa - kappa0], density = EA/2 eps^2 +
 * EI/2 (kappa - kappa0)^2 per unit reference length. */
int ancf_beam_exact_strains(const beam_point *pt, const double *e, double jac,
                            double *out, double *density);

/* K from the identity coefficients iso[c + 4d] and the component-major
 * symmetric rank-one sum Kc (upper triangle valid): node-major, mirrored. */
ANCF_INLINE void beam_assemble_symmetric(const double *iso, const double *Kc,
                                         double *K) {
  for (int dd = 0; dd < 4; ++dd)
    for (int l = 0; l < 3; ++l) {
      const int j = 3 * dd + l, cj = 4 * l + dd;
      for (int c = 0; c <= dd; ++c)
        for (int k = 0; k < 3; ++k) {
          const int i = 3 * c + k, ci = 4 * k + c;
          if (i > j) continue;
          double v = ci <= cj ? Kc[ci + BEAM_NDOF * cj]
                              : Kc[cj + BEAM_NDOF * ci];
          if (k == l) v += iso[c + 4 * dd];
          K[i + BEAM_NDOF * j] = v;
          K[j + BEAM_NDOF * i] = v;
        }
    }
}

#endif
