/* mesh.h - mesh generators: nodes (reference coordinates) and element
 * connectivity of one body. Private to the case loader. */
#ifndef ANCF_MESH_H
#define ANCF_MESH_H

/* Reference nodal coordinates of a generated body. */
typedef struct ancf_mesh {
  int nnodes, nelements;
  int coords_per_node;   /* 6 (beam: r, r_x) */
  int nodes_per_element;
  double *q;             /* [nnodes * coords_per_node]                       */
  int *connectivity;     /* [nelements * nodes_per_element]                  */
  double length_scale;   /* element size                                    */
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
void ancf_mesh_free(ancf_mesh *mesh);

#endif
