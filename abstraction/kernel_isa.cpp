#include "abstraction/kernel_isa.h"

#include <cstdlib>
#include <string>

#include "common/input_error.h"

namespace tradeoff {

const char* kernel_isa_name(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::generic: return "generic";
    case KernelIsa::avx2: return "avx2";
    case KernelIsa::avx512: return "avx512";
  }
  return "?";
}

bool kernel_isa_available(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::generic: return true;
    case KernelIsa::avx2:
#if defined(TRADEOFF_KERNEL_HAVE_AVX2)
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
      return false;
#endif
    case KernelIsa::avx512:
#if defined(TRADEOFF_KERNEL_HAVE_AVX512)
      // The set GCC's x86-64-v4 level names; the kernel's flags use no more.
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
             __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
#else
      return false;
#endif
  }
  return false;
}

std::vector<KernelIsa> available_kernel_isas() {
  std::vector<KernelIsa> out;
  for (KernelIsa isa : {KernelIsa::generic, KernelIsa::avx2, KernelIsa::avx512})
    if (kernel_isa_available(isa)) out.push_back(isa);
  return out;
}

KernelIsa selected_kernel_isa() {
  const char* env = std::getenv("TRADEOFF_KERNEL_ISA");
  const std::string want = env ? env : "";
  const std::vector<KernelIsa> available = available_kernel_isas();
  if (want.empty() || want == "auto") return available.back();
  std::string names;
  for (KernelIsa isa : available) names += std::string(names.empty() ? "" : ", ") + kernel_isa_name(isa);
  for (KernelIsa isa : {KernelIsa::generic, KernelIsa::avx2, KernelIsa::avx512}) {
    if (want != kernel_isa_name(isa)) continue;
    if (!kernel_isa_available(isa))
      throw InputError("environment", 0, "TRADEOFF_KERNEL_ISA",
                       "'" + want + "' cannot run here (this binary and CPU run: " + names + ")");
    return isa;
  }
  throw InputError("environment", 0, "TRADEOFF_KERNEL_ISA",
                   "expected auto or one of " + names + ", got '" + want + "'");
}

}  // namespace tradeoff
