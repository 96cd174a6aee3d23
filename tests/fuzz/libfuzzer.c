/* libfuzzer.c: libFuzzer's entry point for one target of targets.h,
 * chosen when compiling: clang -fsanitize=fuzzer -DFUZZ_TARGET=fuzz_ini.
 * `make fuzz` builds one binary per target (see Makefile.am). */
#include "targets.h"

#ifndef FUZZ_TARGET
#error "compile with -DFUZZ_TARGET=fuzz_NAME (a function of targets.h)"
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return FUZZ_TARGET(data, size);
}
