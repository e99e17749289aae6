/* fuzz_expected.c — libFuzzer target: the expected-directions check of kind
 * uq_directions (vc_expected_directions_check_buffer) on arbitrary bytes.
 * Nothing may crash, leak or hang; errors are expected. */
#include <stdint.h>
#include <stdio.h>

#include "ventcred/registry.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  vc_error err;
  char msg[1024];
  vc_error_clear(&err);
  vc_expected_directions_check_buffer("fuzz.yaml", (const char *)data, size, &err);
  vc_error_format(&err, msg, sizeof msg);
  return 0;
}
