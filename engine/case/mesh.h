/* mesh.h - mesh generators: nodes (reference coordinates) and element
 * connectivity of one body. Private to the case loader. */
#ifndef ANCF_MESH_H
#define ANCF_MESH_H

/* Reference nodal coordinates of a generated body. */
typedef struct ancf_mesh {
  int nnodes, nelements;
  int coords_per_node;   /* 6 (lines: r, r_x), 9 (surfaces: r, r_x, r_y),
                            12 (a rigid body: r, a, b, c) */
  int nodes_per_element;
  double *q;             /* [nnodes * coords_per_node]                       */
  int *connectivity;     /* [nelements * nodes_per_element]                  */
  double length_scale;   /* element size                                    */
  int nx, ny;            /* shells: grid of nx x ny elements, node (i, j) is
                            j (nx + 1) + i; beams: nx = elements, ny = 0     */
  /* the body's radius of curvature (0: straight), smallest span and
   * shortest element edge, for the thin-body checks (set by the loader's
   * body types, engine/case/case_bodies.c; 0 where they do not apply) */
  double thin_radius, thin_span, thin_edge;
} ancf_mesh;

/* Straight beam from a to b, n elements; r_x = unit tangent. */
int ancf_mesh_beam_line(const double a[3], const double b[3], int n,
                        ancf_mesh *mesh);
/* Circular arc p(phi) = c + R (cos phi u + sin phi v), phi from phi0 to phi1
 * (radians), n elements; r_x = unit tangent in the direction of increasing
 * arc length. */
int ancf_mesh_beam_arc(const double c[3], double R, const double u[3],
                       const double v[3], double phi0, double phi1, int n,
                       ancf_mesh *mesh);
/* Flat parallelogram: node (i, j) at o + i (Lx/nx) d1 + j (Ly/ny) d2 with
 * d1 = u, d2 = cos(theta) u + sin(theta) v; r_x = d1, r_y = d2 (unit).
 * Element (i, j) has nodes (i,j), (i+1,j), (i+1,j+1), (i,j+1). */
int ancf_mesh_shell_parallelogram(const double o[3], const double u[3],
                                  const double v[3], double Lx, double Ly,
                                  double theta, int nx, int ny,
                                  ancf_mesh *mesh);
/* Cylindrical patch around the axis through c along w, with (u, v, w) right
 * handed: node (i, j) at c + R (cos phi u + sin phi v) + s w, phi = phi0 +
 * i (phi1 - phi0)/nx + s tan(skew)/R, s = j L/ny. r_x = unit tangent of the
 * circle (direction of increasing i), r_y = unit tangent of the generatrix
 * (a helix when skew != 0) = cos(skew) w + sin(skew) t_phi. */
int ancf_mesh_shell_cylinder(const double c[3], const double u[3],
                             const double v[3], const double w[3], double R,
                             double phi0, double phi1, double L, double skew,
                             int nx, int ny, ancf_mesh *mesh);
/* Cylindrical patch cut by two parallel planes: generatrices straight along
 * w, the ends on the planes s = cut[0] (p - c).u + cut[1] (p - c).v (+ L):
 * node (i, j) at c + R (cos phi u + sin phi v) + (s0(phi) + j L/ny) w;
 * r_x = unit tangent of the cut curve, r_y = w. */
int ancf_mesh_shell_cylinder_cut(const double c[3], const double u[3],
                                 const double v[3], const double w[3],
                                 double R, double phi0, double phi1, double L,
                                 const double cut[2], int nx, int ny,
                                 ancf_mesh *mesh);
/* A rigid body: one node of 12 coordinates [origin, a, b, c] (axes[9]: the
 * unit vectors a, b, c of its frame), one element; size its length scale. */
int ancf_mesh_rigid(const double origin[3], const double axes[9], double size,
                    ancf_mesh *mesh);
void ancf_mesh_free(ancf_mesh *mesh);

#endif
