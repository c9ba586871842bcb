/* SHA-256 (FIPS 180-4) of a byte stream: the digest by which exactgrasp-check and `exactgrasp
 * check --complete` name the contact set a verdict is about (the canonical contact text's bytes,
 * so `sha256sum set.txt` prints the same digest). C only, no library. */
#ifndef EXACTGRASP_SHA256_H
#define EXACTGRASP_SHA256_H
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  uint32_t h[8];
  uint64_t bytes;       /* message length so far */
  unsigned char b[64];  /* the block being filled */
} eg_sha256;

void eg_sha256_init(eg_sha256 *s);
void eg_sha256_add(eg_sha256 *s, const void *data, size_t n);
/* Finishes s and writes the digest as 64 lowercase hex digits and a NUL into hex[65]. */
void eg_sha256_hex(eg_sha256 *s, char hex[65]);

#ifdef __cplusplus
}
#endif
#endif
