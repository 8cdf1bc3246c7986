/* mesh.c - mesh generators: beams (straight line, circular arc), shells
 * (parallelogram, cylindrical patches) and the one node of a rigid body.
 *
 * Nodal gradients are exact unit tangents dr/dX (X the reference arc
 * length), so neighbouring elements share them and a curved reference
 * configuration e_0 is the exact arc sampled at the nodes (Sect. 2; the
 * element's Hermite interpolation between nodes approximates the arc). */
#include "engine/case/mesh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine/base/status.h"

static int ancf_mesh_alloc(ancf_mesh *mesh, int nnodes, int nelements,
                           int cpn, int npe) {
  memset(mesh, 0, sizeof *mesh);
  mesh->nnodes = nnodes;
  mesh->nelements = nelements;
  mesh->coords_per_node = cpn;
  mesh->nodes_per_element = npe;
  mesh->q = calloc((size_t)nnodes * (size_t)cpn, sizeof *mesh->q);
  mesh->connectivity =
      malloc((size_t)nelements * (size_t)npe * sizeof *mesh->connectivity);
  if (!mesh->q || !mesh->connectivity) {
    ancf_mesh_free(mesh);
    return ANCF_ERR_MEMORY;
  }
  return ANCF_OK;
}

static void ancf_mesh_chain(ancf_mesh *mesh) {
  for (int k = 0; k < mesh->nelements; k++) {
    mesh->connectivity[2 * k] = k;
    mesh->connectivity[2 * k + 1] = k + 1;
  }
}

int ancf_mesh_beam_line(const double a[3], const double b[3], int n,
                        ancf_mesh *mesh) {
  ANCF_CALL(ancf_mesh_alloc(mesh, n + 1, n, 6, 2));
  double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  double L = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (int i = 0; i <= n; i++) {
    double s = (double)i / n;
    for (int c = 0; c < 3; c++) {
      mesh->q[6 * i + c] = a[c] + s * d[c];
      mesh->q[6 * i + 3 + c] = d[c] / L;
    }
  }
  ancf_mesh_chain(mesh);
  mesh->length_scale = L / n;
  mesh->nx = n;
  return ANCF_OK;
}

int ancf_mesh_beam_arc(const double c[3], double R, const double u[3],
                       const double v[3], double phi0, double phi1, int n,
                       ancf_mesh *mesh) {
  ANCF_CALL(ancf_mesh_alloc(mesh, n + 1, n, 6, 2));
  double sgn = phi1 > phi0 ? 1.0 : -1.0;
  for (int i = 0; i <= n; i++) {
    double phi = phi0 + (phi1 - phi0) * i / n;
    double cp = cos(phi), sp = sin(phi);
    for (int k = 0; k < 3; k++) {
      mesh->q[6 * i + k] = c[k] + R * (cp * u[k] + sp * v[k]);
      mesh->q[6 * i + 3 + k] = sgn * (-sp * u[k] + cp * v[k]);
    }
  }
  ancf_mesh_chain(mesh);
  mesh->length_scale = R * fabs(phi1 - phi0) / n;
  mesh->nx = n;
  return ANCF_OK;
}

static void ancf_mesh_grid(ancf_mesh *mesh, int nx, int ny) {
  mesh->nx = nx;
  mesh->ny = ny;
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++) {
      int *c = mesh->connectivity + 4 * (j * nx + i);
      c[0] = j * (nx + 1) + i;
      c[1] = j * (nx + 1) + i + 1;
      c[2] = (j + 1) * (nx + 1) + i + 1;
      c[3] = (j + 1) * (nx + 1) + i;
    }
}

int ancf_mesh_shell_parallelogram(const double o[3], const double u[3],
                                  const double v[3], double Lx, double Ly,
                                  double theta, int nx, int ny,
                                  ancf_mesh *mesh) {
  ANCF_CALL(ancf_mesh_alloc(mesh, (nx + 1) * (ny + 1), nx * ny, 9, 4));
  double d2[3];
  for (int k = 0; k < 3; k++)
    d2[k] = cos(theta) * u[k] + sin(theta) * v[k];
  for (int j = 0; j <= ny; j++)
    for (int i = 0; i <= nx; i++) {
      double *q = mesh->q + 9 * (j * (nx + 1) + i);
      for (int k = 0; k < 3; k++) {
        q[k] = o[k] + i * (Lx / nx) * u[k] + j * (Ly / ny) * d2[k];
        q[3 + k] = u[k];
        q[6 + k] = d2[k];
      }
    }
  ancf_mesh_grid(mesh, nx, ny);
  mesh->length_scale = fmin(Lx / nx, Ly / ny);
  return ANCF_OK;
}

int ancf_mesh_shell_cylinder(const double c[3], const double u[3],
                             const double v[3], const double w[3], double R,
                             double phi0, double phi1, double L, double skew,
                             int nx, int ny, ancf_mesh *mesh) {
  ANCF_CALL(ancf_mesh_alloc(mesh, (nx + 1) * (ny + 1), nx * ny, 9, 4));
  double sgn = phi1 > phi0 ? 1.0 : -1.0;
  for (int j = 0; j <= ny; j++)
    for (int i = 0; i <= nx; i++) {
      double s = j * L / ny;
      double phi = phi0 + i * (phi1 - phi0) / nx + s * tan(skew) / R;
      double cp = cos(phi), sp = sin(phi);
      double *q = mesh->q + 9 * (j * (nx + 1) + i);
      for (int k = 0; k < 3; k++) {
        double t = -sp * u[k] + cp * v[k];
        q[k] = c[k] + R * (cp * u[k] + sp * v[k]) + s * w[k];
        q[3 + k] = sgn * t;
        q[6 + k] = cos(skew) * w[k] + sin(skew) * t;
      }
    }
  ancf_mesh_grid(mesh, nx, ny);
  mesh->length_scale =
      fmin(R * fabs(phi1 - phi0) / nx, L / (ny * cos(skew)));
  return ANCF_OK;
}

int ancf_mesh_shell_cylinder_cut(const double c[3], const double u[3],
                                 const double v[3], const double w[3],
                                 double R, double phi0, double phi1, double L,
                                 const double cut[2], int nx, int ny,
                                 ancf_mesh *mesh) {
  ANCF_CALL(ancf_mesh_alloc(mesh, (nx + 1) * (ny + 1), nx * ny, 9, 4));
  double sgn = phi1 > phi0 ? 1.0 : -1.0;
  for (int j = 0; j <= ny; j++)
    for (int i = 0; i <= nx; i++) {
      double phi = phi0 + i * (phi1 - phi0) / nx;
      double cp = cos(phi), sp = sin(phi);
      double s0 = R * (cut[0] * cp + cut[1] * sp);
      double ds0 = R * (-cut[0] * sp + cut[1] * cp);
      double tan_len = sqrt(R * R + ds0 * ds0);
      double *q = mesh->q + 9 * (j * (nx + 1) + i);
      for (int k = 0; k < 3; k++) {
        q[k] = c[k] + R * (cp * u[k] + sp * v[k]) + (s0 + j * L / ny) * w[k];
        q[3 + k] = sgn * (R * (-sp * u[k] + cp * v[k]) + ds0 * w[k]) / tan_len;
        q[6 + k] = w[k];
      }
    }
  ancf_mesh_grid(mesh, nx, ny);
  mesh->length_scale = fmin(R * fabs(phi1 - phi0) / nx, L / ny);
  return ANCF_OK;
}

void ancf_mesh_free(ancf_mesh *mesh) {
  free(mesh->q);
  free(mesh->connectivity);
  mesh->q = NULL;
  mesh->connectivity = NULL;
}

int ancf_mesh_rigid(const double origin[3], const double axes[9], double size,
                    ancf_mesh *mesh) {
  ANCF_CALL(ancf_mesh_alloc(mesh, 1, 1, 12, 1));
  memcpy(mesh->q, origin, 3 * sizeof(double));
  memcpy(mesh->q + 3, axes, 9 * sizeof(double));
  mesh->connectivity[0] = 0;
  mesh->length_scale = size;
  mesh->nx = mesh->ny = 0;
  return ANCF_OK;
}
