#pragma once
// The AddressSanitizer options every executable that can load OSMesa builds in (expanded once
// per executable: app/asan_default_options.cpp, tests/unit/asan_default_options.cpp).
//
// intercept_tls_get_addr=0, because of a guess in the sanitizer runtime (clang 14's, the one
// .ci/setup builds with; GCC's libasan shares the code) that made LeakSanitizer's tracer die
// with SIGSEGV at exit, now and then, in any process that had used llvmpipe. Mesa's libLLVM
// (dlopen'ed with libOSMesa) has general-dynamic TLS, so glibc malloc's a small block for it on
// each thread that uses it: here the UI thread, when it compiles shaders. The runtime's
// __tls_get_addr interceptor records that block for the leak scan, but when the block starts 16
// bytes past a page boundary it takes the 16 bytes before it for a glibc 2.19 TLS header
// {size, start} and records those instead. Under ASan those bytes are ASan's own chunk header,
// so the recorded range is garbage and the tracer faults scanning it ("Tracer caught signal
// 11"). The block is a 48-byte chunk, so its page offset is one of 256 values, set by the heap
// layout before it: fixed run after run for most scripts, varying where threads race for the
// heap; about one run in 256 crashed. With the interception off, dynamic TLS is not scanned
// for pointers; only libLLVM has any here, and its allocations are suppressed anyway
// (tests/sanitizer/lsan.supp). tests/unit/sanitizer_tls_test.cpp puts the block at that offset
// on purpose and runs a leak check.
//
// The options set in ASAN_OPTIONS still win over these, so a run can turn it back on.

#if defined(__SANITIZE_ADDRESS__)
#define CANDIDE_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CANDIDE_UNDER_ASAN 1
#endif
#endif

#if defined(CANDIDE_UNDER_ASAN)
#define CANDIDE_DEFINE_ASAN_DEFAULT_OPTIONS                                                       \
  extern "C" __attribute__((used, visibility("default"))) const char* __asan_default_options() { \
    return "intercept_tls_get_addr=0";                                                            \
  }
#else
#define CANDIDE_DEFINE_ASAN_DEFAULT_OPTIONS
#endif
