/* SHA-256 (FIPS 180-4), for the run manifest's file digests. Small,
 * portable, no dependency; tests/unit/t-sha256.c checks it against the
 * standard's test vectors. */
#ifndef FZ_SHA256_H
#define FZ_SHA256_H

#include <stddef.h>
#include <stdint.h>

typedef struct fz_sha256 {
  uint32_t h[8];
  uint64_t len; /* bytes hashed so far */
  unsigned char buf[64];
  size_t nbuf;
} fz_sha256;

void fz_sha256_init(fz_sha256 *s);
void fz_sha256_update(fz_sha256 *s, const void *data, size_t n);
/* The digest as 64 lowercase hexadecimal digits and a NUL. */
void fz_sha256_hex(fz_sha256 *s, char hex[65]);

#endif
