/* assembly_fd.c - element Jacobians by central differences of the element
 * forces (solver.jacobian: finite_difference; see assembly.h). */
#include <math.h>
#include <stddef.h>

#include "engine/core/assembly.h"

/* Element Jacobian K[ndof*ndof] (and force f if not NULL) of element k at
 * its coordinates a->e, by central differences of its force op (O(h^2)):
 *   K[:, j] = (f(e + h_j E_j) - f(e - h_j E_j)) / (2 h_j),
 *   h_j = eps^(1/3) * (element size for a position, max(1, |e_j|) for a
 *   gradient component),
 * the step that balances truncation (h^2 times the third derivative)
 * against round-off (eps f / h): about 1e-10 relative in K.
 * 2 ndof force calls (+1 for f). Allocation-free (scratch in a). */
int ancf_assembly_element_jacobian_fd(const ancf_assembly *a,
                                      ancf_assembly_work *w, int k,
                                      double *f, double *K) {
  const ancf_scene *m = a->scene;
  const ancf_element_type *T = m->element_type[k];
  const void *data = ancf_scene_element_data(m, k);
  int ndof = T->ndof, pos = 0;
  const double h_rel = 6.0554544523933395e-06; /* cbrt(DBL_EPSILON) */
  double *e = w->e;
  if (f && T->elastic_force(data, e, f) != 0)
    return -1;
  for (int n = m->element_node_start[k]; n < m->element_node_start[k + 1];
       n++) {
    int node = m->element_nodes[n];
    for (int c = 0; c < m->node_ncoord[node]; c++, pos++) {
      double e_j = e[pos];
      double h = h_rel * (c < 3 ? a->fd_length[k] : fmax(1.0, fabs(e_j)));
      /* the steps actually taken (e_j + h is rounded) */
      e[pos] = e_j + h;
      double hp = e[pos] - e_j;
      if (T->elastic_force(data, e, w->fd_plus) != 0)
        return -1;
      e[pos] = e_j - h;
      double hm = e_j - e[pos];
      if (T->elastic_force(data, e, w->fd_minus) != 0)
        return -1;
      e[pos] = e_j;
      double *col = K + (size_t)pos * (size_t)ndof;
      for (int i = 0; i < ndof; i++)
        col[i] = (w->fd_plus[i] - w->fd_minus[i]) / (hp + hm);
    }
  }
  return 0;
}

