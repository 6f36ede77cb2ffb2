// Which CPUs the bench's renderers may run on. `pathlab-bench --threads N`
// keeps the whole bench, and so every renderer it starts, on the first N CPUs
// of its affinity mask: PathLab's oneTBB and SmallVCM's OpenMP (which starts
// one thread per omp_get_num_procs(), the CPUs of its mask) then get the same
// CPUs.
#pragma once
#include <sched.h>

namespace pl::bench {

// The first `n` CPUs of this thread's affinity mask, all of them if `n` <= 0
// or there are fewer. Throws std::runtime_error when the mask cannot be read.
cpu_set_t firstCpus(int n);

// How many CPUs this thread may run on (its affinity mask; the online CPUs
// where the mask does not fit a cpu_set_t).
int availableCpus();

// Keeps the calling thread, and the threads and processes it starts after
// this, on `cpus`. Throws std::runtime_error when the kernel refuses.
void runOn(const cpu_set_t& cpus);

}  // namespace pl::bench
