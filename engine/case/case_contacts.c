/* case_contacts.c - the contacts: block (docs/case-format.md, "contacts";
 * docs/contact.md): each entry is a pair of beam or shell bodies against a
 * rigid primitive (plane, sphere, cylinder) fixed to ground or carried by a
 * rigid body, with its normal law, its friction law and its numerics. The
 * pair makes one contact element per element of its bodies
 * (engine/core/contact/contact.h). Nothing is made for a scene without the
 * block. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/core/contact/beam_contact.h"
#include "engine/case/case_loader.h"

/* bodies: NAME or [NAME, ...]: beams and shells only, each once. */
static int contact_bodies(loader *L, cnode *n, int *bodies, int *nb) {
  int count = n->kind == CN_SEQ ? n->n : 1;
  if (n->kind != CN_SEQ && n->kind != CN_SCALAR)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: bodies: a body's name or a list of them",
                     case_where(L, n));
  if (count < 1 || count > 64)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: bodies: give one to 64 bodies (more: more pairs)",
                     case_where(L, n));
  *nb = 0;
  for (int i = 0; i < count; i++) {
    cnode *item = n->kind == CN_SEQ ? n->items[i] : n;
    int b;
    ANCF_CALL(case_find_body(L, item, &b));
    if (!(L->m->bodies[b].type->kind &
          (ANCF_ELEMENT_LINE | ANCF_ELEMENT_SURFACE)))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: body '%s' is rigid: contact is for beams and "
                       "shells against a primitive (carry the primitive by "
                       "the rigid body: with: {..., body: %s})",
                       case_where(L, item), L->m->bodies[b].name,
                       L->m->bodies[b].name);
    for (int j = 0; j < *nb; j++)
      if (bodies[j] == b)
        return ancf_fail(L->err, ANCF_ERR_INPUT,
                         "%s: body '%s' is listed twice", case_where(L, item),
                         L->m->bodies[b].name);
    bodies[(*nb)++] = b;
  }
  /* in scene order: the pair's contact elements then go by element index
   * (ancf_contact_sample looks them up by bisection) */
  for (int i = 1; i < *nb; i++)
    for (int j = i; j > 0 && bodies[j - 1] > bodies[j]; j--) {
      int t = bodies[j];
      bodies[j] = bodies[j - 1];
      bodies[j - 1] = t;
    }
  return ANCF_OK;
}

/* A unit vector from the case (refused if zero or not finite). */
static int read_direction(loader *L, cnode *map, const char *key,
                          const char *what, double d[3]) {
  cnode *v;
  ANCF_CALL(case_need(L, map, key, what, &v));
  ANCF_CALL(case_read_vec3(L, v, key, d));
  double s = fmax(fabs(d[0]), fmax(fabs(d[1]), fabs(d[2])));
  if (!(s > 0.0) || !isfinite(s))
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: %s of a %s must be a non-zero finite vector",
                     case_where(L, v), key, what);
  double a = d[0] / s, b = d[1] / s, c = d[2] / s,
         len = sqrt(a * a + b * b + c * c);
  d[0] = a / len, d[1] = b / len, d[2] = c / len;
  return ANCF_OK;
}

/* the primitive shapes, in the order of their kinds (contact.h) */
static const char *const primitive_kinds[] = {"plane", "sphere", "cylinder",
                                              NULL};

void case_contact_primitive_list(char *buf, int size) {
  case_name_list(primitive_kinds, buf, size);
}

static int primitive_shape(loader *L, cnode *with, ancf_primitive *P) {
  const char *const *kinds = primitive_kinds;
  cnode *shape = NULL, *v;
  int found = 0;
  for (int k = 0; k < 3; k++)
    if ((v = cn_get(with, kinds[k]))) {
      P->kind = k, shape = v, found++;
    }
  if (found != 1)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: with: needs exactly one primitive: plane: {point, "
                     "normal}, sphere: {center, radius} or cylinder: {point, "
                     "axis, radius, length}",
                     case_where(L, with));
  ANCF_CALL(case_expect_kind(L, shape, CN_MAP, kinds[P->kind]));
  const char *what = kinds[P->kind];
  if (P->kind == ANCF_PRIMITIVE_PLANE) {
    ANCF_CALL(case_need(L, shape, "point", "a plane", &v));
    ANCF_CALL(case_read_vec3(L, v, "point", P->p));
    ANCF_CALL(read_direction(L, shape, "normal", what, P->n));
    return cn_check_unused(shape, "a plane", "point, normal", L->err);
  }
  ANCF_CALL(case_need(L, shape,
                      P->kind == ANCF_PRIMITIVE_SPHERE ? "center" : "point",
                      what, &v));
  ANCF_CALL(case_read_vec3(L, v, "a point", P->p));
  ANCF_CALL(case_need(L, shape, "radius", what, &v));
  ANCF_CALL(case_read_positive(L, v, "radius", &P->radius));
  if (P->kind == ANCF_PRIMITIVE_SPHERE)
    return cn_check_unused(shape, "a sphere", "center, radius", L->err);
  ANCF_CALL(read_direction(L, shape, "axis", what, P->n));
  if ((v = cn_get(shape, "length"))) {
    ANCF_CALL(case_read_positive(L, v, "cylinder length", &P->half_length));
    P->half_length *= 0.5;
  }
  return cn_check_unused(shape, "a cylinder", "point, axis, radius, length",
                         L->err);
}

/* with: {plane | sphere | cylinder: {...}, body: RIGID}: the primitive,
 * given in world coordinates at the reference state, into the frame of its
 * carrier (its body's node, or -1 for ground). */
static int contact_primitive(loader *L, cnode *with, ancf_contact_pair *P) {
  ANCF_CALL(case_expect_kind(L, with, CN_MAP, "with"));
  ANCF_CALL(primitive_shape(L, with, &P->primitive));
  P->body_node = -1;
  cnode *bn = cn_get(with, "body");
  ANCF_CALL(
      cn_check_unused(with, "with", "plane, sphere, cylinder, body", L->err));
  if (!bn)
    return ANCF_OK;
  int b;
  ANCF_CALL(case_find_body(L, bn, &b));
  const ancf_body *bd = &L->m->bodies[b];
  if (!(bd->type->kind & ANCF_ELEMENT_RIGID))
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: body '%s' is not a rigid body: a primitive moves "
                     "with a rigid body (or stays with ground: leave body: "
                     "out)",
                     case_where(L, bn), bd->name);
  P->body_node = bd->first_node;
  const double *q0 = L->m->q_ref + L->m->node_offset[bd->first_node];
  ancf_primitive *G = &P->primitive;
  double p[3], n[3];
  for (int i = 0; i < 3; i++) { /* y = A0^T (x - r0), directions A0^T d */
    const double *a = q0 + 3 + 3 * i;
    p[i] = a[0] * (G->p[0] - q0[0]) + a[1] * (G->p[1] - q0[1]) +
           a[2] * (G->p[2] - q0[2]);
    n[i] = a[0] * G->n[0] + a[1] * G->n[1] + a[2] * G->n[2];
  }
  memcpy(G->p, p, sizeof p);
  memcpy(G->n, n, sizeof n);
  return ANCF_OK;
}

/* friction: {law: NAME, ...}: a friction law of the registry
 * (engine/core/contact/friction_registry.c) and its keys. */
static int contact_friction(loader *L, cnode *f, int dynamic,
                            ancf_contact_law *law) {
  cnode *v;
  ANCF_CALL(case_expect_kind(L, f, CN_MAP, "friction"));
  ANCF_CALL(case_need(L, f, "law", "friction", &v));
  ANCF_CALL(case_expect_kind(L, v, CN_SCALAR, "friction law"));
  const ancf_friction_type *T = ancf_friction_type_find(v->scalar);
  if (!T) {
    char known[256];
    ancf_friction_type_list(known, sizeof known);
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: unknown friction law '%s' (%s; docs/contact.md)",
                     case_where(L, v), v->scalar, known);
  }
  if (T->needs_velocities && !dynamic)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: friction law %s is regularized in the slip speed, "
                     "which a static solve does not have (no friction would "
                     "act): use law: bristle",
                     case_where(L, v), T->name);
  char what[96];
  snprintf(what, sizeof what, "%s friction", T->name);
  case_params P;
  int rc = case_read_params(L, f, what, "law", T->params, &P);
  if (rc == ANCF_OK) {
    ancf_error why;
    int bad = -1;
    law->friction = T;
    if (T->build(law, P.v, &bad, &why) != ANCF_OK)
      rc = case_param_error(L, &P, f, bad, &why);
  }
  case_params_free(&P);
  return rc;
}

/* radius: (beams) or offset: (shells), with their defaults. */
static int contact_radius(loader *L, cnode *e, const cnode *bn,
                          const int *bodies, int nb, double *R) {
  const ancf_scene *m = L->m;
  /* lines touch at a radius about their centre line, surfaces at an
   * offset from their mid-surface */
  unsigned line = m->bodies[bodies[0]].type->kind & ANCF_ELEMENT_LINE;
  const char *key = line ? "radius" : "offset";
  for (int i = 1; i < nb; i++)
    if ((m->bodies[bodies[i]].type->kind & ANCF_ELEMENT_LINE) != line)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: a pair's bodies are all beams or all shells "
                       "(one radius or offset for the pair): make two pairs",
                       case_where(L, e));
  cnode *v = cn_get(e, key);
  if (v)
    return case_read_positive(L, v, key, R);
  *R = INFINITY;
  for (int i = 0; i < nb; i++) {
    /* a line's default: its section's inscribed radius (half the diameter
     * of a circle, half the side of a square; 0 for A and I), elements/
     * element.h; a surface's: half its thickness */
    const ancf_element_params *ep = &L->body_info[bodies[i]].params;
    double r = line ? ep->radius : 0.5 * ep->thickness;
    if (!(r > 0.0))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: body '%s' has no contact radius (its section is "
                       "given by A and I): give radius:",
                       case_where(L, bn), m->bodies[bodies[i]].name);
    if (i > 0 && r != *R)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: the bodies' sections give different radii (%g, "
                       "%g): give %s: or make one pair per body",
                       case_where(L, e), *R, r, key);
    *R = r;
  }
  return ANCF_OK;
}

static int contact_law(loader *L, cnode *e, ancf_contact_pair *P) {
  cnode *v;
  ANCF_CALL(case_need(L, e, "stiffness", "a contact", &v));
  ANCF_CALL(case_read_positive(L, v, "contact stiffness", &P->law.stiffness));
  if ((v = cn_get(e, "damping"))) {
    ANCF_CALL(case_read_number(L, v, &P->law.damping));
    if (!(P->law.damping >= 0.0) || !isfinite(P->law.damping))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: contact damping must be >= 0, got %g",
                       case_where(L, v), P->law.damping);
  }
  P->law.onset = 0.01 * P->radius;
  if ((v = cn_get(e, "onset"))) {
    ANCF_CALL(case_read_positive(L, v, "onset", &P->law.onset));
    if (P->law.onset > P->radius)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: the onset depth %g is more than the contact "
                       "radius %g",
                       case_where(L, v), P->law.onset, P->radius);
  }
  if ((v = cn_get(e, "friction")))
    ANCF_CALL(contact_friction(
        L, v, (L->c->solver->flags & ANCF_SOLVER_DYNAMIC) != 0, &P->law));
  return ANCF_OK;
}

static int contact_numerics(loader *L, cnode *e, const ancf_element_type *T,
                            ancf_contact_pair *P, int *allow_initial) {
  cnode *v;
  P->points = (T->kind & ANCF_ELEMENT_LINE) ? 4 : 3;
  if ((v = cn_get(e, "points")))
    ANCF_CALL(
        case_read_int(L, v, "points", 1, ANCF_CONTACT_MAX_POINTS, &P->points));
  P->max_penetration = 0.5;
  if ((v = cn_get(e, "max_penetration"))) {
    ANCF_CALL(case_read_positive(L, v, "max_penetration", &P->max_penetration));
    if (P->max_penetration > 1.0)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: max_penetration is a fraction of the contact "
                       "radius in (0, 1], got %g",
                       case_where(L, v), P->max_penetration);
  }
  *allow_initial = 0;
  if ((v = cn_get(e, "initial_penetration")))
    ANCF_CALL(case_read_choice(L, v, "initial_penetration", "allowed",
                               "refused", allow_initial));
  return ANCF_OK;
}

/* 1 if pair a repeats pair b: the same bodies and the same primitive on
 * the same carrier. */
static int same_pair(const ancf_contact_pair *a, const int *ba, int na,
                     const ancf_contact_pair *b, const int *bb, int nb) {
  if (na != nb || a->body_node != b->body_node ||
      memcmp(&a->primitive, &b->primitive, sizeof a->primitive) != 0)
    return 0;
  for (int i = 0; i < na; i++)
    if (ba[i] != bb[i])
      return 0;
  return 1;
}

typedef struct pair_bodies {
  int b[64], n;
  int other[64], nother; /* beam against beam: the other side's bodies   */
  int self;              /* a beam body against itself                  */
} pair_bodies;

static int contact_elements(loader *L, ancf_contact_pair *P,
                            const pair_bodies *B, int *cap) {
  ancf_scene *m = L->m;
  P->first_element = m->ncontact_elements;
  for (int i = 0; i < B->n; i++) {
    const ancf_body *bd = &m->bodies[B->b[i]];
    for (int k = bd->first_element; k < bd->first_element + bd->nelements;
         k++) {
      if (case_grow((void **)&m->contact_elements, sizeof(ancf_force_element),
                    cap, m->ncontact_elements + 1))
        return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
      ancf_force_element *fe = &m->contact_elements[m->ncontact_elements];
      ancf_error why;
      int rc = ancf_contact_element_build(fe, m, P, k, &why);
      m->ncontact_elements++; /* freed with the scene, built or not */
      if (rc != ANCF_OK)
        return ancf_fail(L->err, rc, "%s: body '%s': %s",
                         case_where(L, L->body_info[B->b[i]].where), bd->name,
                         why.message);
    }
  }
  P->nelements = m->ncontact_elements - P->first_element;
  return ANCF_OK;
}

/* The initial-penetration check of pair `index` (at the reference). */
static int contact_initial(loader *L, int index, int allow, const cnode *at) {
  ancf_scene *m = L->m;
  const ancf_contact_pair *P = &m->contacts[index];
  ancf_contact_totals T;
  ancf_contact_pair_totals(m, index, m->q_ref, NULL, &T);
  if (!allow && T.max_penetration > P->radius)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: in the reference state the bodies penetrate %s by "
                     "%g, more than the contact radius %g: move them apart, "
                     "or say initial_penetration: allowed if that is meant",
                     case_where(L, at),
                     P->beams ? "each other" : "the primitive",
                     T.max_penetration, P->radius);
  return ANCF_OK;
}

/* Beam against beam: `with: {bodies: [...], radius}` or `self: true`. */
static int contact_beams(loader *L, cnode *e, int index, pair_bodies *B,
                         cnode *bodies_node, cnode *with) {
  ancf_scene *m = L->m;
  ancf_contact_pair *P = &m->contacts[index];
  cnode *v;
  for (int i = 0; i < B->n; i++)
    if (!(m->bodies[B->b[i]].type->kind & ANCF_ELEMENT_LINE))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: body '%s' is a shell: contact between bodies is "
                       "for beams (a shell against rigid primitives only)",
                       case_where(L, bodies_node), m->bodies[B->b[i]].name);
  double Ra, Rb;
  ANCF_CALL(contact_radius(L, e, bodies_node, B->b, B->n, &Ra));
  Rb = Ra;
  if (with) {
    ANCF_CALL(case_expect_kind(L, with, CN_MAP, "with"));
    cnode *wb = cn_get(with, "bodies");
    ANCF_CALL(contact_bodies(L, wb, B->other, &B->nother));
    for (int i = 0; i < B->nother; i++) {
      if (!(m->bodies[B->other[i]].type->kind & ANCF_ELEMENT_LINE))
        return ancf_fail(L->err, ANCF_ERR_INPUT,
                         "%s: body '%s' is a shell: contact between bodies "
                         "is for beams",
                         case_where(L, wb), m->bodies[B->other[i]].name);
      for (int j = 0; j < B->n; j++)
        if (B->other[i] == B->b[j])
          return ancf_fail(L->err, ANCF_ERR_INPUT,
                           "%s: body '%s' is on both sides: a body against "
                           "itself is self: true",
                           case_where(L, wb), m->bodies[B->other[i]].name);
    }
    ANCF_CALL(contact_radius(L, with, wb, B->other, B->nother, &Rb));
    ANCF_CALL(cn_check_unused(with, "with", "bodies, radius", L->err));
  }
  P->radius = fmin(Ra, Rb);
  ANCF_CALL(contact_law(L, e, P));
  if (P->law.friction)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: friction between beams is not implemented: this "
                     "contact would be frictionless; leave friction: out "
                     "(docs/contact.md, limits)",
                     case_where(L, cn_get(e, "friction")));
  P->point_stiffness = P->law.stiffness * (Ra + Rb);
  if ((v = cn_get(e, "point_stiffness")))
    ANCF_CALL(case_read_positive(L, v, "point_stiffness", &P->point_stiffness));
  double exclusion = 6.0 * Ra;
  if ((v = cn_get(e, "self_exclusion"))) {
    if (!B->self)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: self_exclusion is for self: true (the arc "
                       "length within which parts of one body never touch)",
                       case_where(L, v));
    ANCF_CALL(case_read_positive(L, v, "self_exclusion", &exclusion));
  }
  int allow_initial;
  ANCF_CALL(
      contact_numerics(L, e, m->bodies[B->b[0]].type, P, &allow_initial));
  ANCF_CALL(cn_check_unused(e, "a beam contact",
                            "name, bodies, with, self, radius, stiffness, "
                            "point_stiffness, damping, onset, friction, "
                            "points, self_exclusion, max_penetration, "
                            "initial_penetration",
                            L->err));
  ancf_error why;
  if (ancf_beam_contact_build(P, m, B->b, B->n, B->other, B->nother, B->self,
                              exclusion, &why) != ANCF_OK)
    return ancf_fail(L->err, why.code, "%s: %s", case_where(L, bodies_node),
                     why.message);
  ancf_beam_contact_set_radius(P, Ra + Rb);
  return contact_initial(L, index, allow_initial, bodies_node);
}

/* 1 if beam pairs a and b are the same (sides in either order). */
static int same_beams(const pair_bodies *a, const pair_bodies *b) {
  if (a->self != b->self)
    return 0;
  if (a->n == b->n && a->nother == b->nother &&
      !memcmp(a->b, b->b, (size_t)a->n * sizeof *a->b) &&
      !memcmp(a->other, b->other, (size_t)a->nother * sizeof *a->other))
    return 1;
  return a->n == b->nother && a->nother == b->n &&
         !memcmp(a->b, b->other, (size_t)a->n * sizeof *a->b) &&
         !memcmp(a->other, b->b, (size_t)a->nother * sizeof *a->other);
}

static int contact_one(loader *L, cnode *e, int index, pair_bodies *all,
                       int *cap) {
  ancf_scene *m = L->m;
  ancf_contact_pair *P = &m->contacts[index];
  cnode *v;
  ANCF_CALL(case_expect_kind(L, e, CN_MAP, "a contact"));
  snprintf(P->name, sizeof P->name, "contact_%d", index);
  if ((v = cn_get(e, "name")))
    ANCF_CALL(case_read_name(L, v, "contact name", P->name));
  for (int k = 0; k < index; k++)
    if (strcmp(m->contacts[k].name, P->name) == 0)
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: a second contact named "
                       "'%s'",
                       case_where(L, v ? v : e), P->name);
  ANCF_CALL(case_need(L, e, "bodies", "a contact", &v));
  cnode *bodies_node = v;
  pair_bodies *B = &all[index];
  ANCF_CALL(contact_bodies(L, v, B->b, &B->n));
  cnode *with = cn_get(e, "with"), *sn = cn_get(e, "self");
  if (sn)
    ANCF_CALL(case_read_choice(L, sn, "self", "true", "false", &B->self));
  if (B->self && with)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: self: true is the bodies against themselves: "
                     "leave with: out",
                     case_where(L, with));
  if (!B->self && !with)
    return ancf_fail(L->err, ANCF_ERR_INPUT,
                     "%s: a contact needs with: (a primitive, or other "
                     "bodies) or self: true",
                     case_where(L, e));
  if (B->self || (with->kind == CN_MAP && cn_get(with, "bodies"))) {
    ANCF_CALL(contact_beams(L, e, index, B, bodies_node, with));
    for (int k = 0; k < index; k++)
      if (m->contacts[k].beams && same_beams(B, &all[k]))
        return ancf_fail(L->err, ANCF_ERR_INPUT,
                         "%s: this pair repeats contact '%s' (the same "
                         "bodies against each other)",
                         case_where(L, with ? with : sn), m->contacts[k].name);
    return ANCF_OK;
  }
  ANCF_CALL(contact_primitive(L, with, P));
  for (int k = 0; k < index; k++)
    if (!m->contacts[k].beams &&
        same_pair(P, B->b, B->n, &m->contacts[k], all[k].b, all[k].n))
      return ancf_fail(L->err, ANCF_ERR_INPUT,
                       "%s: this pair repeats contact '%s' (the same bodies "
                       "against the same primitive)",
                       case_where(L, with), m->contacts[k].name);
  ANCF_CALL(contact_radius(L, e, bodies_node, B->b, B->n, &P->radius));
  ANCF_CALL(contact_law(L, e, P));
  int allow_initial;
  ANCF_CALL(
      contact_numerics(L, e, m->bodies[B->b[0]].type, P, &allow_initial));
  ANCF_CALL(cn_check_unused(e, "a contact",
                            "name, bodies, with, radius, offset, stiffness, "
                            "damping, onset, friction, points, "
                            "max_penetration, initial_penetration",
                            L->err));
  ANCF_CALL(contact_elements(L, P, B, cap));
  return contact_initial(L, index, allow_initial, with);
}

int case_load_contacts(loader *L, cnode *contacts) {
  if (!contacts)
    return ANCF_OK;
  ANCF_CALL(case_expect_kind(L, contacts, CN_SEQ, "contacts"));
  ANCF_CALL(case_require_solver(L, contacts, ANCF_SOLVER_HANDLES_CONTACT,
                                "the contacts: block is",
                                "contact is not smooth, so a solver that "
                                "linearises about one state cannot take it"));
  ancf_scene *m = L->m;
  /* allocated once: the contact elements point at their pair */
  m->contacts = calloc((size_t)contacts->n + 1, sizeof *m->contacts);
  pair_bodies *all = calloc((size_t)contacts->n + 1, sizeof *all);
  if (!m->contacts || !all) {
    free(all);
    return ancf_fail(L->err, ANCF_ERR_MEMORY, "out of memory");
  }
  int cap = 0, rc = ANCF_OK;
  for (int i = 0; i < contacts->n && rc == ANCF_OK; i++) {
    m->ncontacts = i + 1;
    rc = contact_one(L, contacts->items[i], i, all, &cap);
  }
  free(all);
  return rc;
}
