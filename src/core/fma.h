// GLINT_FMA_CLONES: compile a hot loop twice, so that std::fma in it is one instruction on CPUs
// with FMA instead of a call into glibc.
//
// glint's binaries target baseline x86-64 (no -march), where g++ compiles std::fma to a call of
// glibc's fmaf (which itself dispatches to an FMA instruction where there is one). In the
// per-vertex transforms that call cost 2-3 % of a frame. A function marked GLINT_FMA_CLONES is
// built once for FMA CPUs (std::fma inlined as vfmadd) and once for the rest (the call), and
// the loader picks one per CPU. The results are the same bits either way: fma is exactly
// rounded. That holds only because the project compiles with -ffp-contract=off (top-level
// CMakeLists.txt): with contraction, the FMA clone would also fuse the a*b+c that glint writes
// unfused, and its results would differ from the default clone's.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define GLINT_FMA_CLONES __attribute__((target_clones("fma", "default")))
#else
#define GLINT_FMA_CLONES
#endif
