/* field.h: a cost-to-go map that steers the planner through learned
 * routes.
 *
 * Over a horizontal grid at the route map's 0.25 km, each cell weighs
 * 1 + the least J_route the model holds at that x, y (any height or
 * heading; unseen where it holds none lower); Dijkstra over the eight
 * neighbours from the cells of the goal's horizontal box gives each cell
 * the cheapest weighted distance to the goal.  Heading and height are
 * ignored and steps in the grid's 8 directions overstate straight
 * distances by up to 8%, so it is a guide for the inflated passes, not a
 * bound.
 *
 * A field depends only on the model, its box and the goal's horizontal
 * box, so one built for one flight serves every other whose start gives
 * the same box (atc_field_fits): a stream's flights share theirs.
 *
 * Ownership: atc_field owns its grid; atc_field_free() releases it.
 */
#ifndef ATC_FIELD_H
#define ATC_FIELD_H

#include <stdbool.h>
#include <stddef.h>

#include "model.h"
#include "plan.h"

typedef struct atc_field {
    double x0, y0;        /* centre of cell (0, 0) [km] */
    size_t nx, ny;
    float *h;             /* nx * ny, row-major in y */
    double gx, gy, tol_x, tol_y;   /* the goal box it was built for */
} atc_field;

/* Over the box around start and goal widened by margin_km.  0 or
 * RWY_ENOMEM. */
int atc_field_build(atc_field *f, const atc_model *m, const atc_point *start,
                    const atc_point *goal, const atc_plan_opts *o, double margin_km);
void atc_field_free(atc_field *f);

/* Whether atc_field_build() with these arguments (and f's model) would
 * give f, bit for bit: the same box and goal box. */
bool atc_field_fits(const atc_field *f, const atc_point *start, const atc_point *goal,
                    const atc_plan_opts *o, double margin_km);

/* The cost to go from (x, y) (nearest cell), NAN outside the grid. */
double atc_field_at(const atc_field *f, double x, double y);

#endif
