// LeakSanitizer survives the heap layout that made its tracer crash at the exit of GUI runs
// (render/asan_default_options.h): a child process loads OSMesa (and so Mesa's libLLVM), has
// glibc allocate the thread's dynamic-TLS block of libLLVM at 16 bytes past a page boundary,
// and runs a leak check. With the runtime's __tls_get_addr interception on, that check dies
// with "Tracer caught signal 11"; with this project's built-in options it completes.
// Meaningful under AddressSanitizer only (build-asan); skipped in other builds.
#include <dlfcn.h>
#include <link.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "candide/render/asan_default_options.h"

#if defined(CANDIDE_UNDER_ASAN)
#include <sanitizer/lsan_interface.h>

// glibc's __tls_get_addr argument (x86-64 psABI) and the function itself.
struct TlsIndex {
  unsigned long module, offset;
};
extern "C" void* __tls_get_addr(TlsIndex* index);
#endif

namespace candide {
namespace {

#if defined(CANDIDE_UNDER_ASAN)
// Exit codes of the child besides 0 (the check completed) and LeakSanitizer's own 1.
constexpr int kNoOsmesa = 20, kNoLlvmTls = 21, kNotPlaced = 22;

struct TlsModule {
  size_t id = 0;
  size_t size = 0;
};

int find_llvm_tls(dl_phdr_info* info, size_t, void* data) {
  if (!info->dlpi_name || !std::strstr(info->dlpi_name, "libLLVM") || info->dlpi_tls_modid == 0) return 0;
  auto* m = static_cast<TlsModule*>(data);
  for (int i = 0; i < info->dlpi_phnum; ++i)
    if (info->dlpi_phdr[i].p_type == PT_TLS) m->size = info->dlpi_phdr[i].p_memsz;
  m->id = info->dlpi_tls_modid;
  return 1;
}

std::vector<void*>* g_kept = nullptr;  // reachable, so the leak check has nothing to report

// In the child: returns the exit code.
int place_block_and_check_leaks() {
  if (!dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL)) return kNoOsmesa;
  TlsModule llvm;
  dl_iterate_phdr(find_llvm_tls, &llvm);
  if (llvm.id == 0 || llvm.size == 0) return kNoLlvmTls;
  // Fresh chunks of one size class come at a fixed stride: allocate blocks of the TLS block's
  // size until the next one would start 16 bytes into a page, then let glibc take it.
  g_kept = new std::vector<void*>();
  g_kept->reserve(1 << 20);
  uintptr_t previous = 0, stride = 0;
  for (int i = 0; i < (1 << 20); ++i) {
    void* p = std::malloc(llvm.size);
    g_kept->push_back(p);
    const uintptr_t a = reinterpret_cast<uintptr_t>(p);
    if (previous && a - previous == stride && (a + stride) % 4096 == 16) break;
    stride = a - previous;
    previous = a;
  }
  TlsIndex index{llvm.id, 0};
  const uintptr_t block = reinterpret_cast<uintptr_t>(__tls_get_addr(&index));
  if (block % 4096 != 16) return kNotPlaced;
  __lsan_do_leak_check();  // dies with exit code 1 when the tracer crashes
  return 0;
}
#endif

TEST(SanitizerTls, LeakCheckSurvivesLlvmTlsBlockAtPageOffset16) {
#if !defined(CANDIDE_UNDER_ASAN)
  GTEST_SKIP() << "only meaningful in an AddressSanitizer build";
#else
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) _exit(place_block_and_check_leaks());
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "the child died of signal " << WTERMSIG(status);
  const int code = WEXITSTATUS(status);
  ASSERT_NE(code, kNoOsmesa) << "libOSMesa.so.8 could not be loaded";
  ASSERT_NE(code, kNoLlvmTls) << "OSMesa loaded no libLLVM with thread-local storage";
  ASSERT_NE(code, kNotPlaced) << "the TLS block did not land at page offset 16, so nothing was tested";
  EXPECT_EQ(code, 0) << "LeakSanitizer died during the leak check (its tracer crashed on the TLS block)";
#endif
}

}  // namespace
}  // namespace candide
