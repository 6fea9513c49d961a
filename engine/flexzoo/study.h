/**
 * @file study.h
 * @brief Parameter studies (DESIGN.md 6.4): one variant of a swept case,
 * from its values to its row of summary.csv.
 *
 * A variant is independent of every other: made from the scenario alone
 * (fz_scenario_variant), built, solved and summed up in the calling thread,
 * its model freed before it returns. Any number of threads may run
 * variants of one scenario and registry at once; the rows do not depend on
 * which thread or process made them.
 */
#ifndef FLEXZOO_STUDY_H
#define FLEXZOO_STUDY_H

#include <stdio.h>

#include <flexzoo/registry.h>
#include <flexzoo/scenario.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Outcome of fz_variant_run. */
enum fz_variant_status {
  FZ_VARIANT_OK = 0,
  FZ_VARIANT_FAILED = 1, /**< its row says why (status failed) */
  FZ_VARIANT_NOMEM = -1  /**< no row could be made */
};

/**
 * Run variant @p v of swept case @p ci of @p s. Its summary row (ending
 * in a newline) is returned in @p *row (malloc'd). With @p csv, the
 * variant's own rows are written there too (CASE.csv's columns). A
 * variant that cannot be made (a bad combination), built or solved, or
 * whose path stops at a critical point (buckling) is FZ_VARIANT_FAILED,
 * and its row has status failed and the reason; the study goes on.
 */
int fz_variant_run(const fz_scenario *s, int ci, size_t v,
                   const fz_registry *reg, FILE *csv, char **row);

#ifdef __cplusplus
}
#endif
#endif /* FLEXZOO_STUDY_H */
