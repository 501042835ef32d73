// KernelIsa: the instruction sets the particle kernel is compiled for, and the runtime choice
// among them (the best this CPU runs, or the one TRADEOFF_KERNEL_ISA names), so one binary runs
// everywhere and uses AVX-512 where the CPU has it.
#pragma once

#include <string>
#include <vector>

namespace tradeoff {

enum class KernelIsa { generic, avx2, avx512 };

const char* kernel_isa_name(KernelIsa isa);

// Compiled into this binary and runnable on this CPU.
bool kernel_isa_available(KernelIsa isa);
std::vector<KernelIsa> available_kernel_isas();

// TRADEOFF_KERNEL_ISA (generic, avx2, avx512; unset, empty or "auto": the best available).
// Throws InputError naming the variable when it names no instruction set or one this binary or
// CPU cannot run.
KernelIsa selected_kernel_isa();

}  // namespace tradeoff
