// libFuzzer target: any bytes as a state file -> loadState (the parser of
// `pathlab gui --state` and the GUI's "load"; scripts/fuzz.sh runs it). It
// must throw std::runtime_error (the one-line message naming the field) or
// return a state that saves and loads back to the same JSON; anything else (a
// crash, a sanitizer report, another exception, a hang) is a bug.
#include <unistd.h>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include "gui_state.h"

namespace {

// One scratch file for the process (loadState reads a path, as the GUI does),
// in memory where there is /dev/shm; removed at exit.
struct ScratchFile {
    std::string path =
        access("/dev/shm", W_OK) == 0 ? "/dev/shm/pathlab-fuzz-state-XXXXXX" : "/tmp/pathlab-fuzz-state-XXXXXX";
    ScratchFile() {
        const int fd = mkstemp(path.data());
        if (fd < 0) std::abort();
        close(fd);
    }
    ~ScratchFile() { unlink(path.c_str()); }
};

const std::string& scratchFile() {
    static const ScratchFile file;
    return file.path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string& path = scratchFile();
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f || std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) std::abort();
    pl::app::GuiState s;
    try {
        s = pl::app::loadState(path);
    } catch (const std::runtime_error&) {
        return 0;
    }
    // What was accepted saves (as text) and loads back unchanged.
    const nlohmann::json saved = nlohmann::json::parse(pl::app::stateToJson(s).dump());
    try {
        if (pl::app::stateToJson(pl::app::stateFromJson(saved)) != saved) std::abort();
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "a saved state does not load: %s\n%s\n", e.what(), saved.dump().c_str());
        std::abort();
    }
    return 0;
}
