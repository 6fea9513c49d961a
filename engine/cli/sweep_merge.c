/* `flexzoo merge DIR`: the shards of a job array (summary.K-of-N.csv,
 * variants K, K + N, ...) joined into each case's summary.csv, checked
 * whole: every shard there, of one scenario, none with pending rows. */
#include <config.h>

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sweep_run.h"

#define MAX_SHARDS 100000

/* The scenario digest a shard's manifest records ("" if none). */
static void shard_sha(fz_outdir *d, int k, int n, char sha[65]) {
  char name[96], *line = NULL, *p;
  size_t cap = 0;
  int missing;
  fz_error err = {0};
  FILE *f;
  sha[0] = '\0';
  snprintf(name, sizeof name, "flexzoo-run.%d-of-%d.json", k, n);
  if (!(f = fz_outdir_read(d, name, &missing, &err)))
    return;
  while (getline(&line, &cap, f) > 0)
    if (strstr(line, "\"scenario\": {") &&
        (p = strstr(line, "\"sha256\": \"")) && strlen(p) >= 11 + 65) {
      memcpy(sha, p + 11, 64);
      sha[64] = '\0';
      break;
    }
  free(line);
  fclose(f);
}

/* Merge the N shards of case directory @p name; 0, or -1 (printed). */
static int merge_case(fz_outdir *d, const char *name, int n, char *sha0,
                      size_t *rows_out) {
  FILE **in = calloc((size_t)n, sizeof *in);
  char **line = calloc((size_t)n, sizeof *line);
  size_t *cap = calloc((size_t)n, sizeof *cap);
  char *header = NULL, file[FZ_NAME_MAX + 48];
  fz_outfile *out = NULL;
  fz_error err = {0};
  int rc = -1, missing;
  size_t v = 0, pending = 0;
  if (!in || !line || !cap)
    goto done;
  for (int k = 0; k < n; ++k) {
    char sha[65];
    snprintf(file, sizeof file, "%s/summary.%d-of-%d.csv", name, k, n);
    if (!(in[k] = fz_outdir_read(d, file, &missing, &err))) {
      if (missing)
        fprintf(stderr,
                "flexzoo: merge: %s/%s is missing (shard %d of %d has not "
                "run, or ran elsewhere)\n",
                fz_outdir_path(d), file, k, n);
      else
        fprintf(stderr, "flexzoo: merge: %s\n", err.msg);
      goto done;
    }
    if (getline(&line[k], &cap[k], in[k]) <= 0) {
      fprintf(stderr, "flexzoo: merge: %s/%s is empty\n", fz_outdir_path(d),
              file);
      goto done;
    }
    if (!header) {
      header = strdup(line[k]);
    } else if (strcmp(header, line[k]) != 0) {
      fprintf(stderr,
              "flexzoo: merge: %s/%s has other columns than shard 0: not "
              "the same study\n",
              fz_outdir_path(d), file);
      goto done;
    }
    shard_sha(d, k, n, sha);
    if (k == 0 && !sha0[0])
      memcpy(sha0, sha, 65);
    if (strcmp(sha, sha0) != 0) {
      fprintf(stderr,
              "flexzoo: merge: shard %d of %d of %s/%s was run from another "
              "scenario than shard 0 (SHA-256 %s, not %s)\n",
              k, n, fz_outdir_path(d), name, sha[0] ? sha : "unknown",
              sha0[0] ? sha0 : "unknown");
      goto done;
    }
  }
  snprintf(file, sizeof file, "%s/summary.csv", name);
  if (!header || !(out = fz_outfile_create(d, file, &err))) {
    fprintf(stderr, "flexzoo: merge: %s\n", err.msg);
    goto done;
  }
  fputs(header, fz_outfile_stream(out));
  /* Round robin: variant v is shard v mod N's next row. */
  for (;; ++v) {
    const int k = (int)(v % (size_t)n);
    char *end;
    if (getline(&line[k], &cap[k], in[k]) <= 0)
      break;
    if (strtoull(line[k], &end, 10) != v || *end != ',') {
      fprintf(stderr,
              "flexzoo: merge: %s/%s/summary.%d-of-%d.csv: expected variant "
              "%zu next, found '%.20s'\n",
              fz_outdir_path(d), name, k, n, v, line[k]);
      goto done;
    }
    pending += strncmp(end, ",pending,", 9) == 0;
    fputs(line[k], fz_outfile_stream(out));
  }
  /* Every shard ends where the study does. */
  for (int k = 0; k < n; ++k)
    if (getline(&line[k], &cap[k], in[k]) > 0) {
      fprintf(stderr,
              "flexzoo: merge: %s/%s/summary.%d-of-%d.csv goes on past "
              "variant %zu, where shard %d ends: not the same study\n",
              fz_outdir_path(d), name, k, n, v, (int)(v % (size_t)n));
      goto done;
    }
  if (pending) {
    fprintf(stderr,
            "flexzoo: merge: %s/%s: %zu variant%s pending (a shard was "
            "interrupted): run it again with --resume, then merge\n",
            fz_outdir_path(d), name, pending, pending == 1 ? " is" : "s are");
    goto done;
  }
  fz_outfile_set_rows(out, (long)v);
  rc = fz_outfile_commit(out, &err);
  out = NULL;
  if (rc < 0)
    fprintf(stderr, "flexzoo: merge: %s\n", err.msg);
  *rows_out = v;
done:
  fz_outfile_abort(out);
  for (int k = 0; in && k < n; ++k) {
    if (in[k])
      fclose(in[k]);
    free(line[k]);
  }
  free(in);
  free(line);
  free(cap);
  free(header);
  return rc;
}

int sweep_merge(const char *dir, int quiet) {
  fz_error err = {0};
  fz_outdir *d = fz_outdir_open(dir, &err);
  fz_manifest_info info;
  char sha[65] = "";
  DIR *top;
  struct dirent *e;
  int rc = 0, merged = 0, fd;
  if (!d) {
    fprintf(stderr, "flexzoo: %s\n", err.msg);
    return 1;
  }
  if ((fd = fz_outdir_fd(d, NULL, &err)) < 0 || (fd = dup(fd)) < 0 ||
      !(top = fdopendir(fd))) {
    fprintf(stderr, "flexzoo: merge: cannot list %s: %s\n", dir,
            err.msg[0] ? err.msg : strerror(errno));
    fz_outdir_close(d);
    return 1;
  }
  while (rc == 0 && (e = readdir(top))) {
    struct stat st;
    DIR *sub;
    struct dirent *f;
    int n = 0, sfd;
    size_t rows = 0;
    if (e->d_name[0] == '.' || strlen(e->d_name) >= FZ_NAME_MAX ||
        strspn(e->d_name, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                          "0123456789._-") != strlen(e->d_name) ||
        fstatat(dirfd(top), e->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0 ||
        !S_ISDIR(st.st_mode))
      continue;
    if ((sfd = openat(dirfd(top), e->d_name,
                      O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC)) < 0 ||
        !(sub = fdopendir(sfd))) {
      if (sfd >= 0)
        close(sfd);
      continue;
    }
    /* The shards' N: one for the whole case. */
    while ((f = readdir(sub))) {
      int k, nn, len = 0;
      if (sscanf(f->d_name, "summary.%d-of-%d.csv%n", &k, &nn, &len) == 2 &&
          f->d_name[len] == '\0' && nn >= 1 && nn <= MAX_SHARDS && k >= 0 &&
          k < nn) {
        if (n && nn != n) {
          fprintf(stderr,
                  "flexzoo: merge: %s/%s holds shards of %d and of %d: "
                  "remove the older ones\n",
                  dir, e->d_name, n, nn);
          rc = 1;
          break;
        }
        n = nn;
      }
    }
    closedir(sub);
    if (rc || !n)
      continue;
    if (merge_case(d, e->d_name, n, sha, &rows) < 0) {
      rc = 1;
      break;
    }
    ++merged;
    if (!quiet)
      fprintf(stderr, "flexzoo: merged %d shards of %s: %zu variants\n", n,
              e->d_name, rows);
    {
      /* The study's figure, from the merged summary. */
      char summary[FZ_NAME_MAX + 16];
      const char *env = getenv("FLEXZOO_GNUPLOT");
      const char *gnuplot = env && *env ? env : FZ_GNUPLOT;
      snprintf(summary, sizeof summary, "%s/summary.csv", e->d_name);
      /* (no scenario here: a hinge parameter's axis has no unit) */
      if (fz_plot_sweep_script(d, e->d_name, summary, NULL, &err) > 0 &&
          gnuplot[0]) {
        char stem[FZ_NAME_MAX + 8];
        snprintf(stem, sizeof stem, "%s-sweep", e->d_name);
        if (fz_plot_render_script(d, gnuplot, stem,
                                  FZ_PLOT_SVG | FZ_PLOT_PNG, NULL, &err) < 0)
          fprintf(stderr, "flexzoo: merge: plots failed: %s\n", err.msg);
      }
    }
  }
  closedir(top);
  if (rc == 0 && merged == 0) {
    fprintf(stderr, "flexzoo: merge: no shards (NAME/summary.K-of-N.csv) in "
                    "%s\n",
            dir);
    rc = 1;
  }
  memset(&info, 0, sizeof info);
  info.scenario = "(merged shards)";
  info.scenario_sha256 = sha[0] ? sha : NULL;
  if (rc == 0 && fz_outdir_manifest(d, &info, 1, &err) < 0) {
    fprintf(stderr, "flexzoo: %s\n", err.msg);
    rc = 1;
  }
  fz_outdir_close(d);
  return rc;
}
