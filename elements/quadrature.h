/* quadrature.h - Gauss-Legendre rules on [0, 1] for the element kernels. */
#ifndef ANCF_QUADRATURE_H
#define ANCF_QUADRATURE_H

/* n points: nodes x[n] in (0, 1), weights w[n] summing to 1. */
void ancf_gauss_legendre(int n, double *x, double *w);

#endif
