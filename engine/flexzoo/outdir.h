/**
 * @file outdir.h
 * @brief An output directory that no hostile or careless use can corrupt.
 *
 * - It is opened without following a symbolic link: a path whose last
 *   component is a link is refused (the components before it are the
 *   user's choice), and everything below is reached through the opened
 *   directory's descriptor (openat, renameat), never by path again.
 * - It is locked (an fcntl advisory lock on DIR/.flexzoo.lock) for as long
 *   as it is open: a second run into it refuses, naming the first run's
 *   process.
 * - Every file is written under a temporary name beside its target
 *   (`.NAME.tmp-PID`, created with O_CREAT | O_EXCL | O_NOFOLLOW) and
 *   renamed into place only when complete, so a file appears whole or not
 *   at all, and a symbolic link planted in its place is replaced, never
 *   written through. A file that cannot be replaced (another user's, in a
 *   sticky directory) is an error saying so.
 * - The files written (rows, bytes, SHA-256) and the earlier run's files
 *   that were not written again (stale) go into the run manifest
 *   DIR/flexzoo-run.json, itself written the same way, with
 *   `"complete": true` last once the run has finished.
 */
#ifndef FLEXZOO_OUTDIR_H
#define FLEXZOO_OUTDIR_H

#include <stdio.h>

#include <flexzoo/plugin.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Name of the run manifest inside the output directory. */
#define FZ_MANIFEST_NAME "flexzoo-run.json"
/** Name of the lock file inside the output directory. */
#define FZ_LOCK_NAME ".flexzoo.lock"
/** Longest output path accepted (a longer one is refused, never cut). */
#define FZ_OUTPATH_MAX 4000

typedef struct fz_outdir fz_outdir;
typedef struct fz_outfile fz_outfile;

/**
 * Open (creating it and its parents if needed) and lock the output
 * directory @p path. NULL with @p err when the path is empty or too long,
 * its last component is a symbolic link or not a directory, it cannot be
 * created or opened, or another process holds the lock (its PID named).
 * The previous run's manifest, if any, is read for the stale files.
 */
fz_outdir *fz_outdir_open(const char *path, fz_error *err);
/**
 * The same for one shard of a study (`--shard K/N`, @p tag "K-of-N"): its
 * own lock (.flexzoo-TAG.lock) and manifest (flexzoo-run.TAG.json), so that
 * the shards of a job array write into one directory side by side. @p tag
 * NULL is fz_outdir_open().
 */
fz_outdir *fz_outdir_open_shard(const char *path, const char *tag,
                                fz_error *err);
/** The manifest's name in this directory (a shard's has its tag). */
const char *fz_outdir_manifest_name(const fz_outdir *d);
/** The scenario digest the previous run's manifest recorded (NULL: none),
 * for --resume: only a summary of the same scenario is resumed. */
const char *fz_outdir_previous_sha256(const fz_outdir *d);
/**
 * Open @p name ("NAME/summary.csv") for reading, never through a link.
 * NULL with *@p missing set when there is no such file, or with @p err.
 */
FILE *fz_outdir_read(fz_outdir *d, const char *name, int *missing,
                     fz_error *err);

/**
 * Record @p name, a file an earlier run wrote and this one keeps as it is
 * (a resumed study's variant files), for the manifest: its rows, bytes and
 * SHA-256, as if written again (never through a link).
 */
int fz_outdir_keep(fz_outdir *d, const char *name, long rows, fz_error *err);

/** Release the lock and free (NULL is fine); files are left as they are. */
void fz_outdir_close(fz_outdir *d);
/** The path as given. */
const char *fz_outdir_path(const fz_outdir *d);

/**
 * Start writing @p name ("leaf.csv", or "plots/fig4-icr-distance.gp": one
 * level of subdirectory, created if needed and refused if it is a link)
 * under a temporary name. NULL with @p err on failure.
 */
fz_outfile *fz_outfile_create(fz_outdir *d, const char *name, fz_error *err);
/** The stream to write to. */
FILE *fz_outfile_stream(fz_outfile *f);
/** The data rows the file holds, for the manifest (-1: not a table). */
void fz_outfile_set_rows(fz_outfile *f, long rows);
/**
 * Finish: flush, sync, digest and rename into place; the file is recorded
 * for the manifest. On failure the temporary is removed and @p err says
 * what failed, with the system's reason. @p f is freed either way.
 */
int fz_outfile_commit(fz_outfile *f, fz_error *err);
/** Give up: remove the temporary; @p f is freed (NULL is fine). */
void fz_outfile_abort(fz_outfile *f);

/**
 * Move a file that a child process wrote into the private scratch
 * directory (fz_outdir_scratch) into place as @p name, recording it.
 */
int fz_outdir_adopt(fz_outdir *d, const char *scratch_name, const char *name,
                    long rows, fz_error *err);
/**
 * A private scratch directory for a child's output (gnuplot's pictures),
 * created on first use under the directory of @p name's subdirectory
 * ("plots/x.svg": DIR/plots/.scratch-PID), mode 0700; its path relative to
 * that subdirectory, with a trailing slash, is written to @p rel.
 */
int fz_outdir_scratch(fz_outdir *d, const char *subdir, char *rel, size_t size,
                      fz_error *err);

/** A file a child will write into the scratch directory of @p subdir:
 * removed by fz_outdir_abort_temporaries until it is adopted. */
int fz_outdir_scratch_expect(fz_outdir *d, const char *subdir,
                             const char *scratch_name, fz_error *err);

/** Descriptor of the directory itself (@p subdir NULL) or of a
 * subdirectory (created if needed, never through a link), for a child's
 * fchdir; owned by @p d. */
int fz_outdir_fd(fz_outdir *d, const char *subdir, fz_error *err);

/**
 * Remove @p name (a file of an earlier run: a failed case's, or a stale
 * one). A missing file is fine. Never follows a link (a link is removed).
 */
int fz_outdir_remove(fz_outdir *d, const char *name, fz_error *err);

/** Files of the previous run's manifest that this run has not written. */
size_t fz_outdir_stale_count(const fz_outdir *d);
const char *fz_outdir_stale(const fz_outdir *d, size_t i);

/** Forget the stale files (after they were removed: --clean). */
void fz_outdir_forget_stale(fz_outdir *d);

/** What the manifest says besides the files. */
typedef struct fz_manifest_info {
  const char *scenario;   /**< the scenario's path as given */
  const char *scenario_sha256; /**< its digest (64 hex digits) or NULL */
  const char *failed[64]; /**< names of the cases that failed */
  int nfailed;
} fz_manifest_info;

/**
 * Write DIR/flexzoo-run.json (atomically): program version, scenario and
 * its SHA-256, process, start and end time (UTC), every file written with
 * its rows, bytes and SHA-256, the stale files, the failed cases and, last,
 * `"complete": true` when @p complete.
 */
int fz_outdir_manifest(fz_outdir *d, const fz_manifest_info *info,
                       int complete, fz_error *err);

/**
 * Remove every temporary file still open. Only async-signal-safe calls:
 * meant for an interrupt handler before the process dies.
 */
void fz_outdir_abort_temporaries(fz_outdir *d);

/** SHA-256 of a file's contents (64 hex digits); < 0 with @p err. */
int fz_sha256_file(const char *path, char hex[65], fz_error *err);

#ifdef __cplusplus
}
#endif
#endif /* FLEXZOO_OUTDIR_H */
