/* The table of quantities (flexzoo/quantity.h): the rules every layer
 * relies on. Row i has bit 1 << i; words and columns are unique; the
 * values of all rows fit an output row; a quantity that some solver kind
 * lacks says why; every figure named exists; the derived masks and orders
 * are those of the rows. */
#include <stdlib.h>
#include <string.h>

#include <flexzoo/flexzoo.h>

#include "../tap.h"

int main(void) {
  const size_t n = fz_quantity_count();
  int bits = 1, words = 1, cols = 1, why = 1, figs = 1, fills = 1;
  size_t total = 0;
  char msg[256] = "";

  tap_plan(12);
  tap_ok(n >= 8 && n <= 32, "the table has %zu rows (8 to 32)", n);
  for (size_t i = 0; i < n; ++i) {
    const fz_quantity_info *q = fz_quantity_get(i);
    if (q->bit != 1u << i)
      bits = 0;
    if (fz_quantity_find(q->word, strlen(q->word)) != q ||
        fz_quantity_by_bit(q->bit) != q ||
        strcmp(fz_quantity_name(q->bit), q->word) != 0)
      words = 0;
    if (fz_quantity_slot(q) != total)
      cols = 0;
    /* Columns in CASE.csv, or a file of its own. */
    if ((q->ncolumns < 1 && !q->file) || q->ncolumns > FZ_QUANTITY_MAX_COLUMNS)
      cols = 0;
    for (int k = 0; k < q->ncolumns; ++k) {
      /* A column name is unique over the whole table and carries a unit. */
      for (size_t j = 0; j <= i; ++j) {
        const fz_quantity_info *r = fz_quantity_get(j);
        for (int l = 0; l < (j == i ? k : r->ncolumns); ++l)
          if (strcmp(r->columns[l], q->columns[k]) == 0) {
            cols = 0;
            snprintf(msg, sizeof msg, "column %s twice", q->columns[k]);
          }
      }
      if (!strchr(q->columns[k], '_'))
        cols = 0;
    }
    total += (size_t)q->ncolumns;
    if (q->solvers != ((1u << FZ_SOLVER_STATIC) | (1u << FZ_SOLVER_DYNAMIC)) &&
        !(q->why_not && strlen(q->why_not) > 20))
      why = 0;
    if ((!q->fill && !q->file) || !q->doc)
      fills = 0;
    if (q->need < FZ_NEED_STATE || q->need > FZ_NEED_SUPPORT)
      fills = 0;
    /* Every figure the row names is one the plots write. */
    for (const char *p = q->figures; *p;) {
      size_t len = strcspn(p, " "), f, found = 0;
      for (f = 0; f < fz_plot_figure_count(); ++f)
        found |= strlen(fz_plot_figure_name(f)) == len &&
                 strncmp(fz_plot_figure_name(f), p, len) == 0;
      if (!found) {
        figs = 0;
        snprintf(msg, sizeof msg, "figure %.*s unknown", (int)len, p);
      }
      p += len;
      p += strspn(p, " ");
    }
  }
  tap_ok(bits, "row i has the bit 1 << i");
  tap_ok(words, "words, bits and rows find each other");
  tap_ok(cols, "columns: unique, with a unit, consecutive slots %s", msg);
  tap_ok(total <= FZ_SAMPLE_MAX, "all %zu columns fit an output row (%d)",
         total, FZ_SAMPLE_MAX);
  tap_ok(why, "a quantity a solver kind lacks says why");
  tap_ok(figs, "every figure a row names exists %s", msg);
  tap_ok(fills, "every row computes its values (or has a file) and a need");
  tap_ok(fz_quantity_find("torq", 4) == NULL &&
             fz_quantity_find("torque_Nmm", 10) == NULL &&
             fz_quantity_by_bit(3u) == NULL,
         "unknown words and bit sets find nothing");
  tap_ok(fz_quantities_default() ==
             (FZ_Q_TORQUE | FZ_Q_STIFFNESS | FZ_Q_FIXED_CENTRODE |
              FZ_Q_MOVING_CENTRODE | FZ_Q_ICR_DISTANCE | FZ_Q_INFLECTION),
         "the default quantities are the paper's six");
  tap_ok(fz_quantities_order(FZ_Q_TORQUE | FZ_Q_REFERENCE_POINT |
                             FZ_Q_FREQUENCIES) == 0 &&
             fz_quantities_order(FZ_Q_TORQUE | FZ_Q_ICR_DISTANCE) == 1 &&
             fz_quantities_order(FZ_Q_INFLECTION) == 2,
         "path orders: torque 0, Delta 1, inflection 2");
  tap_ok(fz_quantities_need_modes(FZ_Q_FREQUENCIES | FZ_Q_TORQUE) &&
             !fz_quantities_need_modes(fz_quantities_default()),
         "only frequencies need a modal analysis");
  return tap_done();
}
