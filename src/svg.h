/* SPDX-License-Identifier: ISC */
/*
 * svg.h - the little of SVG that plots need, written by hand: a document,
 * text that is always well-formed XML, and numbers in the C locale's
 * notation (the program never sets LC_NUMERIC, so printf's is).
 */
#ifndef SVG_H
#define SVG_H

#include <stdio.h>

/*
 * The XML declaration and an SVG 1.1 <svg> root of width x height
 * pixels, with title (escaped) as the document's <title>.
 */
void svg_begin(FILE *f, double width, double height, const char *title);

/* Close the root. */
void svg_end(FILE *f);

/*
 * Write s as XML character data or an attribute value: markup characters
 * escaped, control bytes and bytes that are not UTF-8 written as '?', so
 * any take name or file name gives a well-formed document.
 */
void svg_escape(FILE *f, const char *s);

/* <text x y class>s</text>, s escaped. */
void svg_text(FILE *f, double x, double y, const char *cls, const char *s);

#endif
