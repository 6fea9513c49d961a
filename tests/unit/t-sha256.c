/* SHA-256 against FIPS 180-4's examples and sha256sum's answers, fed in
 * pieces of every size so the buffering is exercised too. */
#include <stdlib.h>
#include <string.h>

#include "../../engine/util/sha256.h"
#include "../tap.h"

static void hex_of(const char *msg, size_t n, size_t piece, char out[65]) {
  fz_sha256 s;
  fz_sha256_init(&s);
  for (size_t i = 0; i < n; i += piece)
    fz_sha256_update(&s, msg + i, n - i < piece ? n - i : piece);
  fz_sha256_hex(&s, out);
}

int main(void) {
  static const struct {
    const char *msg, *want;
  } v[] = {
      {"", "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"},
      {"abc",
       "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"},
      {"abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq",
       "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"},
      {"abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmn"
       "hijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu",
       "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1"},
  };
  char *million = malloc(1000000), hex[65];
  tap_plan(6);
  for (size_t i = 0; i < sizeof v / sizeof v[0]; ++i) {
    int ok = 1;
    for (size_t piece = 1; piece <= 130; ++piece) {
      hex_of(v[i].msg, strlen(v[i].msg), piece, hex);
      ok &= strcmp(hex, v[i].want) == 0;
    }
    tap_ok(ok, "FIPS 180-4 example %zu, in pieces of 1 to 130 bytes", i + 1);
  }
  memset(million, 'a', 1000000);
  hex_of(million, 1000000, 4099, hex);
  tap_ok(strcmp(hex, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d"
                     "39ccc7112cd0") == 0,
         "a million 'a' (%s)", hex);
  /* 55, 56 and 64 bytes: the padding's edge cases. */
  {
    int ok = 1;
    static const char *const want[3] = {
        "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318",
        "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a",
        "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb"};
    static const size_t len[3] = {55, 56, 64};
    for (int k = 0; k < 3; ++k) {
      hex_of(million, len[k], 7, hex);
      ok &= strcmp(hex, want[k]) == 0;
      if (strcmp(hex, want[k]) != 0)
        tap_diag("%zu bytes: %s", len[k], hex);
    }
    tap_ok(ok, "55, 56 and 64 bytes of 'a'");
  }
  free(million);
  return tap_done();
}
