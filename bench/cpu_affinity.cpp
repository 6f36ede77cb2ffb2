#include "cpu_affinity.h"
#include <cerrno>
#include <cstring>
#include <unistd.h>
#include <stdexcept>
#include <string>

namespace pl::bench {

namespace {

cpu_set_t currentCpus() {
    cpu_set_t all;
    CPU_ZERO(&all);
    if (sched_getaffinity(0, sizeof all, &all) != 0)
        throw std::runtime_error(std::string("cannot read the CPU affinity: ") + std::strerror(errno));
    return all;
}

}  // namespace

cpu_set_t firstCpus(int n) {
    const cpu_set_t all = currentCpus();
    cpu_set_t some;
    CPU_ZERO(&some);
    int kept = 0;
    for (int c = 0; c < CPU_SETSIZE && (n <= 0 || kept < n); ++c)
        if (CPU_ISSET(c, &all)) {
            CPU_SET(c, &some);
            ++kept;
        }
    return some;
}

int availableCpus() {
    try {
        const cpu_set_t all = currentCpus();
        return CPU_COUNT(&all);
    } catch (const std::runtime_error&) {  // a mask wider than cpu_set_t (> 1024 CPUs)
        return int(sysconf(_SC_NPROCESSORS_ONLN));
    }
}

void runOn(const cpu_set_t& cpus) {
    if (sched_setaffinity(0, sizeof cpus, &cpus) != 0)
        throw std::runtime_error(std::string("cannot set the CPU affinity: ") + std::strerror(errno));
}

}  // namespace pl::bench
