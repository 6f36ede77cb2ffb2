// libFuzzer target: any bytes -> the tour reader (scripts/fuzz.sh runs it).
// It must throw std::runtime_error (one line) or return a tour that writes
// back to JSON and reads again to the same tour, every step's state an
// object; anything else (a crash, a sanitizer report, another exception) is a bug.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include "tour_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, false);
    if (j.is_discarded()) return 0;
    try {
        const pl::app::Tour t = pl::app::tourFromJson(j);
        const nlohmann::json written = pl::app::tourToJson(t);
        if (pl::app::tourToJson(pl::app::tourFromJson(written)) != written) std::abort();
        for (size_t i = 0; i < t.steps.size(); ++i)
            if (!pl::app::resolvedState(t, i).is_object()) std::abort();
    } catch (const std::runtime_error& e) {
        if (std::string(e.what()).find('\n') != std::string::npos) std::abort();  // one line
    }
    return 0;
}
