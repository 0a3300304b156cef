/* Small dense linear algebra for the engine. */
#ifndef VBIX_DENSE_H
#define VBIX_DENSE_H

/* Solves the n x n system a x = b by Gaussian elimination with partial
 * pivoting; a is row-major with rows `stride` doubles apart; a and b are
 * destroyed, x is left in b. 0 on success, 1 for a singular matrix. */
int dense_solve(int n, int stride, double *a, double *b);

/* dense_solve for a complex n x n system (rows n apart), as the frequency
 * response solves it. */
int dense_solve_complex(int n, double _Complex *a, double _Complex *b);

/* The largest matrix dense_invert takes (the lumped DOFs: vehicle + TMDs). */
#define DENSE_MAX 16

/* inv = a^-1 for the n x n matrix a (rows `stride` apart; inv's `istride`)
 * by Gauss-Jordan with partial pivoting; a is kept. 0 on success, 1 for a
 * singular matrix or n outside 1..DENSE_MAX. */
int dense_invert(int n, int stride, const double *a, double *inv, int istride);

#endif
