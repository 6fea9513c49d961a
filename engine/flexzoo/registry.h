/**
 * @file registry.h
 * @brief Finding and loading hinge plugins (libltdl).
 *
 * Search order: directories added with fz_registry_add_dir() (the CLI's
 * `--plugin-dir`), then each entry of `FLEXZOO_PLUGIN_PATH` (colon
 * separated), then the installed plugin directory. Within one directory,
 * modules are taken in name order; `.la` files are preferred to the `.so`
 * beside them (libltdl reads them, which lets tests load uninstalled
 * plugins from the build tree).
 *
 * A module is refused, with a message naming the file and the reason, when
 * it lacks the #FZ_PLUGIN_SYMBOL symbol, has a different ABI major or a
 * newer minor, a descriptor smaller than ABI 1.0's, a missing required
 * field (name, description, build callback, a parameter name or unit), an
 * inconsistent parameter table (default outside its range, duplicate
 * parameter), a file or directory anyone may write (unless allowed), or a
 * name already taken by a module found earlier (recorded as shadowed).
 * Loaded modules are recorded by their absolute path.
 */
#ifndef FLEXZOO_REGISTRY_H
#define FLEXZOO_REGISTRY_H

#include <flexzoo/plugin.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fz_registry fz_registry;

/** One loaded hinge plugin. */
typedef struct fz_plugin_entry {
  const fz_hinge_type *type; /**< the module's descriptor */
  const char *file;          /**< the file it came from */
} fz_plugin_entry;

/** What kind of problem a module had. */
enum fz_plugin_problem_kind {
  FZ_PLUGIN_REFUSED = 0, /**< not loaded: broken, wrong ABI, insecure, ... */
  FZ_PLUGIN_SHADOWED = 1 /**< its name was taken by a module found earlier
                              on the search path, which is the one used */
};

/** One refused module. */
typedef struct fz_plugin_problem {
  const char *file;   /**< the file refused (absolute when it could be
                           resolved) */
  const char *reason; /**< why */
  const char *name;   /**< the hinge name it declares, NULL if unknown */
  int kind;           /**< enum fz_plugin_problem_kind */
} fz_plugin_problem;

/** New, empty registry (nothing scanned yet). */
fz_registry *fz_registry_new(fz_error *err);
/** Free a registry and unload its modules (NULL is fine). */
void fz_registry_free(fz_registry *r);

/**
 * Load modules from directories or files that anyone may write (mode o+w)
 * too; by default they are refused, since anyone could have put code
 * there (call before scan).
 */
void fz_registry_allow_insecure(fz_registry *r, int allow);

/** Add a search directory ahead of FLEXZOO_PLUGIN_PATH (call before scan). */
int fz_registry_add_dir(fz_registry *r, const char *dir, fz_error *err);

/**
 * Scan the search path and load every module. Refused modules are recorded
 * as problems, not errors: scanning carries on. Returns 0, or < 0 only when
 * libltdl itself fails.
 */
int fz_registry_scan(fz_registry *r, fz_error *err);

/** Load one module file directly (also used by scan). */
int fz_registry_load_file(fz_registry *r, const char *file, fz_error *err);

/** Number of loaded plugins, and the i-th (in search order). */
size_t fz_registry_count(const fz_registry *r);
const fz_plugin_entry *fz_registry_get(const fz_registry *r, size_t i);

/** Loaded plugin by name, or NULL. */
const fz_plugin_entry *fz_registry_find(const fz_registry *r, const char *name);

/**
 * Why no plugin named @p name was loaded, if a module was refused that
 * declares that name or whose file is named after it ("two_flexure_cross.la"
 * for "two-flexure-cross"); NULL otherwise.
 */
const fz_plugin_problem *fz_registry_refused(const fz_registry *r,
                                             const char *name);

/** Modules refused while scanning. */
size_t fz_registry_problem_count(const fz_registry *r);
const fz_plugin_problem *fz_registry_problem(const fz_registry *r, size_t i);

/** The installed plugin directory compiled into the library. */
const char *fz_registry_default_dir(void);

/**
 * Check a descriptor as the loader does; on failure fills @p err with the
 * reason (without the file name) and returns < 0.
 */
int fz_hinge_type_check(const fz_hinge_type *t, fz_error *err);

#ifdef __cplusplus
}
#endif
#endif /* FLEXZOO_REGISTRY_H */
