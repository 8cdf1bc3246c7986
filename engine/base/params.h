/* params.h - the case-file parameters of a kind (a constraint kind,
 * constraints/constraint.h; a load type, engine/core/load.h; a force
 * element, engine/core/force_element.h; an element type's keys in a body
 * block, elements/element.h): each kind
 * declares its keys and what they hold in a table of ancf_param; the case
 * loader (the only code that knows YAML) resolves them into
 * ancf_param_value and hands them to the kind's build op. So a new kind
 * needs no change in the loader.
 */
#ifndef ANCF_PARAMS_H
#define ANCF_PARAMS_H

#include "engine/base/ramp.h"

/* A node as a kind (constraint, load) sees it. */
typedef struct ancf_node_ref {
  int node;          /* scene node index (for messages)                    */
  int offset;        /* its first coordinate in q                          */
  int ncoord;        /* its coordinates: r, r_x (6) or r, r_x, r_y (9)     */
  const double *q0;  /* [ncoord] its reference coordinates                 */
  int body;          /* its body                                           */
} ancf_node_ref;

/* A material point: its position is linear in the coordinates,
 * p = sum_j weight[j] q[block[j] .. block[j] + 3) (a node's position: one
 * block of weight 1; a point inside an element or of a rigid body: the
 * element's shape functions there, elements/element.h material_point). */
#define ANCF_POINT_MAX_BLOCKS 12
typedef struct ancf_point_ref {
  int nblocks;
  int block[ANCF_POINT_MAX_BLOCKS];    /* first coordinate of each 3-block */
  double weight[ANCF_POINT_MAX_BLOCKS];
  double p0[3];      /* its reference position                             */
  int node;          /* the node whose position it is, or -1               */
  int body;          /* its body                                           */
  /* The directions the point carries, for joints that bind directions:
   * nframe consecutive 3-blocks from coordinate `frame` - a rigid body's
   * frame a, b, c (nframe 3: its points are points of a frame), a shell
   * node's gradients r_x, r_y (2), a beam node's r_x (1); none inside an
   * element (nframe 0). frame0: their reference values. */
  int frame, nframe;
  double frame0[9];
} ancf_point_ref;

/* p = the point's position at the coordinates q. */
static inline void ancf_point_position(const ancf_point_ref *P,
                                       const double *q, double p[3]) {
  p[0] = p[1] = p[2] = 0.0;
  for (int j = 0; j < P->nblocks; j++)
    for (int k = 0; k < 3; k++)
      p[k] += P->weight[j] * q[P->block[j] + k];
}

/* What a key of a kind's parameter table holds in the case file; the
 * loader resolves it (docs/case-format.md, "Node selectors"). */
enum ancf_param_kind {
  ANCF_PARAM_NODE,           /* a selector of exactly one node             */
  ANCF_PARAM_NODE_OR_GROUND, /* the same, or the word ground (no node)     */
  ANCF_PARAM_NODES,          /* a selector of one or more nodes            */
  ANCF_PARAM_SHELL_EDGE,     /* {body: B, edge: i0|i1|j0|j1} of a shell:
                                its nodes in grid order, `along`, the
                                offset (3 or 6) of the gradient along it,
                                `body` and `edge` (0 i0, 1 i1, 2 j0, 3 j1) */
  ANCF_PARAM_COMPONENTS,     /* a list of names x, y, z, rx.x ... ry.z (an
                                ANCF node) or a.x ... c.z (a rigid body),
                                as indices into a node's coordinates: 0..8,
                                and ANCF_COMPONENT_RIGID + 3..11 for the
                                rigid body's names (ancf_component_index) */
  ANCF_PARAM_NUMBERS,        /* a number, or a list of numbers             */
  ANCF_PARAM_NUMBER,         /* one number                                 */
  ANCF_PARAM_RAMP,           /* a time function (engine/base/ramp.h)       */
  ANCF_PARAM_VECTOR,         /* [x, y, z] (in numbers, nnumbers = 3)       */
  ANCF_PARAM_BODY,           /* a body's name (in body)                    */
  ANCF_PARAM_POINT,          /* a material point (in point): a selector of
                                one node, {body: B, local: [X, Y, Z]} (a
                                rigid body's body-frame point) or {body: B,
                                element: K, xi: [..]} (inside an element) */
  ANCF_PARAM_POINT_OR_GROUND, /* the same, or the word ground (npoints 0)  */
  ANCF_PARAM_FLAG,           /* true or false (in flag)                    */
  ANCF_PARAM_FRAME,          /* the frame a vector is given in: world (flag
                                0, the default) or body (flag 1)           */
  ANCF_PARAM_JOINT,          /* a joint's name (in joint: its index among
                                the scene's constraints)                   */
  ANCF_PARAM_SECTION,        /* a cross-section {shape: square, side: h},
                                {shape: circle, diameter: d} or {A: a, I:
                                i} (I optional): in numbers [A, I, R], I 0
                                when not given, R the radius of the
                                inscribed circle (0 for {A, I})            */
  ANCF_PARAM_WORD            /* one word (in word), which the kind checks  */
};

/* A component index of COMPONENTS named for a rigid body's node */
#define ANCF_COMPONENT_RIGID 100

/* The index of component k (of COMPONENTS) in a node of ncoord
 * coordinates, or -1 if the name is not one of that node's. */
static inline int ancf_component_index(int k, int ncoord) {
  if (k >= ANCF_COMPONENT_RIGID)
    return ncoord == 12 ? k - ANCF_COMPONENT_RIGID : -1;
  if (ncoord == 12)
    return k < 3 ? k : -1;
  return k < ncoord ? k : -1;
}

typedef struct ancf_param {
  const char *key;       /* the case-file key                              */
  int kind;              /* enum ancf_param_kind                           */
  int required;
} ancf_param;

/* The value of one parameter, resolved by the loader (present = 0: the key
 * was not given; an optional RAMP then is linear, an optional BODY -1).
 * Arrays are the loader's, valid during build only: a kind copies what it
 * keeps. */
typedef struct ancf_param_value {
  int present;
  ancf_node_ref *nodes;  /* [nnodes] NODE*, SHELL_EDGE (NODE_OR_GROUND: 0
                            nodes for ground)                              */
  int nnodes;
  int along;             /* SHELL_EDGE                                     */
  int body, edge;        /* SHELL_EDGE, BODY (body -1: not given)          */
  int *components;       /* [ncomponents] COMPONENTS                       */
  int ncomponents;
  double *numbers;       /* [nnumbers] NUMBER(S)                           */
  int nnumbers;
  ancf_point_ref point;  /* POINT*                                         */
  int npoints;           /* 1, or 0 for ground                             */
  ancf_ramp ramp;        /* RAMP                                           */
  int flag;              /* FLAG: 1 for true; FRAME: 1 for body            */
  int joint;             /* JOINT: index into the scene's constraints      */
  const char *word;      /* WORD                                           */
} ancf_param_value;

#endif
