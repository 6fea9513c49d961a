/**
 * @file flexzoo.h
 * @brief libflexzoo: elasto-kinematic analysis of flexure hinges.
 *
 * Include this for the whole engine API; a hinge plugin needs only
 * <flexzoo/plugin.h>.
 */
#ifndef FLEXZOO_H
#define FLEXZOO_H

#include <flexzoo/invariants.h>
#include <flexzoo/model.h>
#include <flexzoo/plot.h>
#include <flexzoo/plugin.h>
#include <flexzoo/quantity.h>
#include <flexzoo/registry.h>
#include <flexzoo/run.h>
#include <flexzoo/scenario.h>
#include <flexzoo/settings.h>
#include <flexzoo/solver.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Library version string, e.g. "0.1.0". */
const char *fz_version(void);

#ifdef __cplusplus
}
#endif
#endif /* FLEXZOO_H */
