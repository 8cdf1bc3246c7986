/* contact.h - contact of beams and shells with rigid surfaces (docs/
 * contact.md): the primitives and their gap functions (primitive.c), the
 * normal and friction laws at one contact point (contact_law.c), the
 * contact pairs of a scene and the contact elements that carry them into
 * the assembly (contact_element.c).
 *
 * A pair (`contacts:` in the case file) is a set of beam or shell bodies
 * against a rigid primitive, fixed to ground or to a rigid body. It makes
 * one contact element per element of its bodies: a force element
 * (engine/core/force_element.h) on the element's nodes (and the rigid
 * body's node), so the assembly, the sparsity pattern and the Jacobians
 * need nothing of their own. Each contact element integrates the contact
 * line (beam) or surface (shell) load over its Gauss points: a beam is a
 * tube of the contact radius about its axis, a shell a sheet offset by
 * half its thickness on both sides of its mid-surface.
 *
 * Everything is computed in the primitive's frame: y = A^T (r - r_B) for a
 * primitive on a rigid body (A = [a b c], r_B its origin: natural
 * coordinates), y = r for one fixed to ground; y is bilinear in the
 * coordinates, so the virtual work of a force F (in that frame) on the
 * relative displacement is F . dy.
 */
#ifndef ANCF_CONTACT_H
#define ANCF_CONTACT_H

#include "engine/base/params.h"
#include "engine/base/status.h"
#include "engine/core/force_element.h"

/* ---- primitives (primitive.c) -------------------------------------------- */
enum ancf_primitive_kind {
  ANCF_PRIMITIVE_PLANE,   /* half-space n . (y - p) >= 0                  */
  ANCF_PRIMITIVE_SPHERE,  /* |y - p| >= radius                             */
  ANCF_PRIMITIVE_CYLINDER /* |(I - n n^T)(y - p)| >= radius, optional
                             finite length along n                       */
};

typedef struct ancf_primitive {
  int kind;
  double p[3];        /* plane: a point; sphere: centre; cylinder: a point
                         of its axis (the middle of a finite one)         */
  double n[3];        /* plane: unit outward normal; cylinder: unit axis  */
  double radius;      /* sphere, cylinder                                  */
  double half_length; /* finite cylinder: half its length; 0: infinite    */
} ancf_primitive;

/* The signed distance g of the point y from the primitive's surface minus
 * `offset` (the contact radius: negative g is a penetration), its gradient
 * n = dg/dy (a unit vector, the outward normal) and Hessian N = d2g/dy2
 * (3 x 3, symmetric). Returns 1 where the gap is not defined (on a
 * sphere's centre or a cylinder's axis, beyond a finite cylinder's ends):
 * no contact there. */
int ancf_primitive_gap(const ancf_primitive *P, const double y[3],
                       double offset, double *g, double n[3], double N[9]);

/* ---- the laws at one point (contact_law.c, friction_*.c) ------------------
 */
struct ancf_friction_type;

typedef struct ancf_contact_law {
  double stiffness; /* k, normal force per unit length (area) and depth   */
  double damping;   /* c, per unit length (area) and penetration rate     */
  double onset;     /* delta: the depth over which the stiffness ramps
                       from 0 to k (the force is C1 in the depth)         */
  const struct ancf_friction_type *friction; /* its kind, NULL: none       */
  double mu;         /* Coulomb coefficient                                */
  double slip_speed; /* eps of the regularized law                         */
  double tangential_stiffness; /* k_t of the bristle law, per unit length  */
} ancf_contact_law;

/* One point's contact state in the primitive's frame. */
typedef struct ancf_contact_point {
  double g, n[3], N[9]; /* gap, normal, its Hessian (primitive_gap)      */
  const double *y, *yd; /* position and velocity [3]                      */
  const double *anchor; /* bristle: the anchor [3] (NULL otherwise)       */
  int statics;          /* velocities are zero: no damping                */
} ancf_contact_point;

/* What the law gives at a point: the force F on the body's point (per unit
 * length or area), dF/dy and dF/dyd (3 x 3, column-major), the normal
 * force, the friction force, the stored (penalty and bristle) energy and
 * the power the friction dissipates (>= 0), all per unit length or area. */
typedef struct ancf_contact_force {
  double F[3], Fy[9], Fv[9];
  double normal, tangential[3], energy, dissipation;
  int stick; /* bristle: 1 while sticking                       */
} ancf_contact_force;

/* The normal law alone at depth p and depth rate pd: f_N = max(f_n(p) +
 * c pd s(p), 0), its derivatives and the stored energy (per unit length or
 * area; beam against beam uses it on its own gap). */
typedef struct ancf_contact_normal {
  double force, dp, dpdot, energy;
} ancf_contact_normal;
void ancf_contact_normal_force(const ancf_contact_law *law, double p, double pd,
                               int statics, ancf_contact_normal *out);

/* The normal force at a point and its gradients (rows) in y and y', the
 * penalty energy: what a friction law builds on. */
typedef struct ancf_contact_normal_state {
  double p, fN, dfy[3], dfv[3], energy;
} ancf_contact_normal_state;
void ancf_contact_normal_state_at(const ancf_contact_law *law,
                                  const ancf_contact_point *pt,
                                  ancf_contact_normal_state *S);

/* A friction law: one file (friction_*.c) and one line in
 * friction_registry.c (docs/architecture.md). Its keys besides `law` are
 * its parameter table; build fills the law's numbers it uses. */
typedef struct ancf_friction_type {
  const char *name;         /* friction: {law: NAME}                      */
  const ancf_param *params; /* its keys (mu, ...)                         */
  int (*build)(ancf_contact_law *law, const ancf_param_value *values,
               int *bad_param, ancf_error *err);
  int needs_velocities; /* 1: a static solve refuses it               */
  int anchored;         /* 1: a tangential anchor per contact point,
                           state carried between steps                */
  /* adds its force to out (F, Fy, Fv, tangential, energy, dissipation,
   * stick) at a point in contact with the normal state S */
  void (*eval)(const ancf_contact_law *law, const ancf_contact_point *pt,
               const ancf_contact_normal_state *S, ancf_contact_force *out);
  /* anchored laws: the anchor after an accepted step, in contact */
  void (*commit)(const ancf_contact_law *law, const ancf_contact_point *pt,
                 const ancf_contact_normal_state *S, double *anchor);
  /* for output at a point between the Gauss points (no anchor there): its
   * force per unit length or area, from the force of the law there */
  double (*sample)(const ancf_contact_law *law, const ancf_contact_force *cf);
} ancf_friction_type;
const ancf_friction_type *ancf_friction_type_find(const char *name);
void ancf_friction_type_list(char *buf, int size);

/* The law at a point in contact (g < 0 or within the onset): F and its
 * derivatives; all zero when g >= 0. */
void ancf_contact_law_eval(const ancf_contact_law *law,
                           const ancf_contact_point *pt,
                           ancf_contact_force *out);
/* Bristle: the anchor after an accepted step at pt (moved along the slip
 * direction so that the tangential spring carries mu F_n while slipping;
 * reset to y out of contact). */
void ancf_contact_law_commit(const ancf_contact_law *law,
                             const ancf_contact_point *pt, double *anchor);

/* ---- pairs and their elements (contact_element.c) --------------------------
 */
#define ANCF_CONTACT_MAX_POINTS 10 /* Gauss points per element direction */

/* Totals of a pair at a state (summary.json, the contact probe). */
typedef struct ancf_contact_totals {
  int active_points;      /* points with g < 0                               */
  double max_penetration; /* largest -g                                      */
  double normal[3];       /* total normal force on the bodies (world frame)  */
  double tangential[3];   /* total friction force on them (world frame)      */
  double energy;          /* penalty and bristle energy                      */
  double dissipation;     /* friction power                                  */
} ancf_contact_totals;

typedef struct ancf_beam_set ancf_beam_set; /* beam_contact.c */

typedef struct ancf_contact_pair {
  char name[64];
  /* beam against beam (or a beam with itself): the set, else NULL (a
   * primitive: the fields below up to `radius` describe it) */
  ancf_beam_set *beams;
  double point_stiffness;   /* beams crossing: force per unit depth        */
  ancf_primitive primitive; /* in the frame of `body_node` (or world)      */
  int body_node;            /* the rigid body's node carrying it, or -1    */
  ancf_contact_law law;
  double radius;          /* contact radius (beams) or offset (shells)   */
  int points;             /* Gauss points per element direction          */
  double max_penetration; /* a penetration beyond this fraction of the
                             radius stops the run                        */
  int first_element, nelements; /* its contact elements in the scene's list */
  /* the friction work since the start (summed at accepted steps) and the
   * last accepted step's friction power and time, for the trapezoid rule */
  double dissipated, last_power, last_t;
  int have_last;
  /* the largest penetration of the accepted states and its time */
  double worst_penetration, worst_t;
} ancf_contact_pair;

/* The contact element of pair `pair` on scene element k: fills fe (its
 * nodes, its data; fe->type is ancf_contact_element_type). */
struct ancf_scene;
int ancf_contact_element_build(ancf_force_element *fe,
                               const struct ancf_scene *s,
                               ancf_contact_pair *pair, int k, ancf_error *err);
extern const ancf_force_type ancf_contact_element_type;

/* The contact at the material point xi of scene element k (all pairs of
 * its body summed) at the full coordinates q and velocities v (NULL:
 * statics), for output: the normal force per unit length (beam) or area
 * (shell), the friction force's magnitude per unit length or area, and the
 * slip speed |v_t|. Zeros out of contact. */
void ancf_contact_sample(const struct ancf_scene *s, int k, const double *xi,
                         const double *q, const double *v, double *pressure,
                         double *friction, double *slip);

/* The smallest gap over the Gauss points of primitive pair `pair` at the
 * full coordinates q (+inf without a point where the gap is defined): an
 * event function for contact onset (bench/ida_contact_events.c). */
double ancf_contact_min_gap(const struct ancf_scene *s, int pair,
                            const double *q);

/* The pair's totals at the full coordinates q and velocities v (NULL:
 * statics). */
int ancf_contact_pair_totals(const struct ancf_scene *s, int pair,
                             const double *q, const double *v,
                             ancf_contact_totals *out);

#endif
