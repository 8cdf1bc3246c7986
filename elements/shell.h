/* shell.h - what the two files of the thin shell element share (private
 * to elements/shell.c, the kernels, and elements/shell_reference.c, the
 * reference data): sizes, the per-element reference data and the shape
 * functions. The element itself is described in shell.c. */
#ifndef ANCF_SHELL_H
#define ANCF_SHELL_H

#include "elements/dense.h"
#include "elements/element.h"

#define SHELL_NODES 4
#define SHELL_NSHAPE 12               /* shape functions = 3-blocks of e   */
#define SHELL_NDOF 36
#define SHELL_MAX_GAUSS_POINTS 6      /* per direction                     */
#define SHELL_DEFAULT_GAUSS_POINTS 3
#define SHELL_MASS_GAUSS_POINTS 6     /* rule for mass and gravity         */
#define SHELL_EDGE_GAUSS_POINTS 20    /* rule for the edge lengths a, b    */
#define SHELL_LENGTH_TOLERANCE 1e-14
#define SHELL_LENGTH_MAX_ITERATIONS 100
#define SHELL_MIN_AREA 1e-10          /* |g1 x g2| / (a b) below: degenerate */
#define SHELL_NU 9                    /* columns of U in the Jacobian      */
#define SHELL_ISOSKEW 48              /* rows of the identity/skew product */
#define SHELL_EDGE_LOAD_POINTS 4      /* Gauss points per edge for edge loads:
                                         exact for the force (cubic S) */

/* Shape functions and derivatives at one point, scaled by a and b. */
typedef struct shell_shape {
  double S[SHELL_NSHAPE], Sx[SHELL_NSHAPE], Sy[SHELL_NSHAPE];
  double Sxx[SHELL_NSHAPE], Sxy[SHELL_NSHAPE], Syy[SHELL_NSHAPE];
} shell_shape;

/* The derivatives of the shape functions, what the stiffness kernels read
 * (S itself is not needed there: 25% less reference data per point). */
typedef struct shell_derivs {
  double Sx[SHELL_NSHAPE], Sy[SHELL_NSHAPE];
  double Sxx[SHELL_NSHAPE], Sxy[SHELL_NSHAPE], Syy[SHELL_NSHAPE];
} shell_derivs;

/* Reference data at one quadrature point of the stiffness rule. The
 * bending matrix is Db = t^2/12 Dm (shell_data.bending_scale). */
typedef struct shell_point {
  shell_derivs sh;
  double Dm[9];       /* t w |t0| P_T^T D P_T, 3x3 symmetric (row-major)   */
  double G0[3];       /* [G0_11, G0_22, G0_12]                             */
  double kappa0[3];   /* [k0_11, k0_22, k0_12], Eq. (43) with n0           */
} shell_point;

/* What bending: exact (elements/shell_exact.c) adds per stiffness point: it
 * works in the reference-orthonormal frame, so it keeps P_T
 * (shell_voigt_transform, row-major) and the weight t w |t0| (the paper's
 * Dm = weight P_T^T D P_T). */
typedef struct shell_frame {
  double PT[9];
  double weight;
} shell_frame;

/* Reference data at one Gauss point of an edge, for edge loads. */
typedef struct shell_edge_point {
  double S[SHELL_NSHAPE];   /* shape functions                             */
  double Sn[SHELL_NSHAPE];  /* derivative across the edge                  */
  double w;                 /* weight x reference arc length |dr0/ds| ds   */
} shell_edge_point;

/* Per-element reference data (ancf_shell_element.data_size bytes). */
typedef struct shell_data {
  shell_edge_point edge[4][SHELL_EDGE_LOAD_POINTS];
  int npoints;                                    /* points per direction */
  double bending_scale;                           /* t^2/12: Db = that Dm  */
  double a, b;                                    /* edge lengths          */
  double mass_coef[SHELL_NSHAPE * SHELL_NSHAPE];  /* rho t Int S_c S_d dA0 */
  double gravity_coef[SHELL_NSHAPE];              /* rho t Int S_c dA0     */
  /* for the strain measures at any (xi, eta) (shell_strains): e0, t and
   * the plane-stress D = plane_modulus [[1,nu,0],[nu,1,0],[0,0,(1-nu)/2]] */
  double ref_coords[SHELL_NDOF];
  double thickness;                               /* t                     */
  double plane_modulus;                           /* E / (1 - nu^2)        */
  double nu;                                      /* Poisson's ratio       */
  shell_point point[SHELL_MAX_GAUSS_POINTS * SHELL_MAX_GAUSS_POINTS];
  shell_frame frame[SHELL_MAX_GAUSS_POINTS * SHELL_MAX_GAUSS_POINTS];
  int bending_exact;  /* 0: bending: paper (shell.c), 1: exact (shell_exact.c) */
  int edge_coupling;  /* 1: coupled across its edges (shell_coupling.c)   */
  double edge_penalty; /* beta of the coupling's penalty                  */
} shell_data;

/* Kinematics at one point of the current configuration. */
typedef struct shell_state {
  double g1[3], g2[3];       /* r_xi, r_eta                         */
  double r11[3], r22[3], r12[3];
  double n[3];               /* unit(g1 x g2)                       */
  double inv_t;              /* 1 / |g1 x g2|                       */
  double Ev[3];              /* [E11, E22, 2 E12], E = (G - G0)/2   */
  double Kv[3];              /* [k11-k011, k22-k022, 2 (k12-k012)]  */
} shell_state;


/* Shape functions and all derivatives up to order 2 at (x, y) = (xi, eta),
 * the gradient functions scaled by the edge lengths a (c%3 == 1) and b
 * (c%3 == 2) (shell_reference.c). */
void ancf_shell_shape_eval(double x, double y, double a, double b,
                           shell_shape *s);

/* The reference frame at an arbitrary point (xi, eta) of an initialised
 * element, exactly as init_reference forms it at its stiffness points:
 * shape functions sh, |t0| = |r0_xi x r0_eta|, T (Eqs. (25), (29)), G0 =
 * [G0_11, G0_22, G0_12] and kappa0 (Eq. (43) with n0), from the reference
 * nodal coordinates kept in d. Non-zero if the reference is degenerate
 * there (|t0| <= 1e-10 a b). For the strain measures (shell.c). */
int ancf_shell_reference_at(const shell_data *d, double xi, double eta,
                            shell_shape *sh, double *jac, double T[4],
                            double G0[3], double kappa0[3]);

/* The Voigt form P_T of eps = T^T E T (Eq. (33)) and likewise of the
 * curvature change (Eq. (56)): [eps_11, eps_22, 2 eps_12] = P_T [E11, E22,
 * 2 E12] in the reference-orthonormal frame (e1, e2) of Eq. (25); PT
 * row-major, T = [T11, T12, T21, T22]. */
ANCF_INLINE void shell_voigt_transform(const double T[4], double PT[9]) {
  const double T11 = T[0], T12 = T[1], T21 = T[2], T22 = T[3];
  PT[0] = T11 * T11;
  PT[1] = T21 * T21;
  PT[2] = T11 * T21;
  PT[3] = T12 * T12;
  PT[4] = T22 * T22;
  PT[5] = T12 * T22;
  PT[6] = 2 * T11 * T12;
  PT[7] = 2 * T21 * T22;
  PT[8] = T11 * T22 + T21 * T12;
}

/* The bending: exact kernels (elements/shell_exact.c), which the element's
 * ops call when d->bending_exact is set; same conventions as the ops. */
int ancf_shell_exact_energy(const shell_data *d, const double *e, double *U);
int ancf_shell_exact_force(const shell_data *d, const double *e, double *f);
int ancf_shell_exact_jacobian(const shell_data *d, const double *e, double *f,
                              double *K);
/* The measures of bending: exact at a point with the reference data pt (its
 * sh, G0, kappa0; not Dm) and frame fr (its PT): membrane eps[3] and
 * curvature change kap[3] in Voigt [11, 22, 2*12] of the
 * reference-orthonormal frame. */
/* The edge coupling (elements/shell_coupling.c), see element.h. */
size_t ancf_shell_coupling_size(void);
int ancf_shell_coupling_init(void *out, const void *data1, int edge1,
                             const void *data2, int edge2, int reversed,
                             ancf_error *err);
int ancf_shell_coupling_eval(const void *data, const double *e1,
                             const double *e2, double *U, double *f,
                             double *K);
/* The linear functionals c[p] . kappa of the exact measure's curvature
 * change at np points (pts, frs: sh, G0, kappa0 and PT): its values[p], the
 * gradient grad_sum of sum_p scale[p] c[p] . kappa(p) and, if hess is not
 * NULL, that sum's Hessian (36 x 36, symmetric) and each point's own
 * gradient grads[p], in one pass over the points. For the edge coupling
 * (shell_coupling.c). */
int ancf_shell_exact_linear_points(const shell_point *pts,
                                   const shell_frame *frs,
                                   const double (*c)[3],
                                   const double *scale, int np,
                                   const double *e, double *values,
                                   double (*grads)[SHELL_NDOF],
                                   double *grad_sum, double *hess);
int ancf_shell_exact_measures(const shell_data *d, const shell_point *pt,
                              const shell_frame *fr, const double *e,
                              double eps[3], double kap[3]);

/* The element's init_reference op (shell_reference.c). */
int ancf_shell_init_reference(void *data, const double *e0,
                              const ancf_element_params *p, ancf_error *err);

/* v = sum_c coef_c e_c over the twelve 3-blocks of e. */
ANCF_INLINE void shell_interpolate(const double coef[SHELL_NSHAPE],
                                     const double *e, double v[3]) {
  double v0 = 0.0, v1 = 0.0, v2 = 0.0;
  for (int c = 0; c < SHELL_NSHAPE; ++c) {
    v0 += coef[c] * e[3 * c];
    v1 += coef[c] * e[3 * c + 1];
    v2 += coef[c] * e[3 * c + 2];
  }
  v[0] = v0;
  v[1] = v1;
  v[2] = v2;
}

#endif
