/* SPDX-License-Identifier: ISC */
/*
 * haar.c - Haar wavelets for the motion detail (section 4.4).
 *
 * The averaging form of the transform: a pair (a, b) becomes the mean
 * (a + b) / 2 and the half difference (a - b) / 2, so the inverse is a
 * plain sum and difference and reconstruction is exact up to rounding.
 */
#include <string.h>

#include "internal.h"

void
pm_haar_forward(double *x, size_t n, int levels, double *tmp)
{
	size_t len = n;

	for (int l = 0; l < levels && len >= 2; l++, len /= 2) {
		size_t half = len / 2;

		for (size_t i = 0; i < half; i++) {
			tmp[i] = (x[2 * i] + x[2 * i + 1]) / 2;
			tmp[half + i] = (x[2 * i] - x[2 * i + 1]) / 2;
		}
		memcpy(x, tmp, len * sizeof *x);
	}
}

void
pm_haar_inverse(double *x, size_t n, int levels, double *tmp)
{
	int done = 0;

	/* The forward pass stops early on short inputs; undo as many. */
	for (size_t len = n; done < levels && len >= 2; len /= 2)
		done++;
	for (int l = done - 1; l >= 0; l--) {
		size_t len = n >> l, half = len / 2;

		for (size_t i = 0; i < half; i++) {
			tmp[2 * i] = x[i] + x[half + i];
			tmp[2 * i + 1] = x[i] - x[half + i];
		}
		memcpy(x, tmp, len * sizeof *x);
	}
}

void
pm_haar_highpass(const double *x, size_t n, int levels, double *out,
    double *tmp)
{
	size_t block = (size_t)1 << levels;
	size_t padded = (n + block - 1) / block * block;
	double *buf = tmp, *scratch = tmp + padded;

	if (n == 0)
		return;
	memcpy(buf, x, n * sizeof *x);
	for (size_t i = n; i < padded; i++)
		buf[i] = x[n - 1];
	pm_haar_forward(buf, padded, levels, scratch);
	/* Drop the smooth part; recompose the details of every level. */
	memset(buf, 0, (padded >> levels) * sizeof *buf);
	pm_haar_inverse(buf, padded, levels, scratch);
	memcpy(out, buf, n * sizeof *out);
}
