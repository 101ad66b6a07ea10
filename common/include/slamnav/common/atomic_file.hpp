#pragma once
// Files written whole or not at all: the writer fills a temporary file beside the target, which
// then replaces it by a rename. A reader (the planner loading a map, lcm-spy's user opening a
// PNG) or a service restarted after a crash sees the old file or the new one, never half. The
// temporary file is synced before the rename and the folder after it, so a power cut leaves
// one of the two as well.
#include <functional>
#include <string>

namespace slamnav {

// `write` fills the temporary path it is given: beside `path`, with the same extension (writers
// such as cv::imwrite go by it). Errors name the file.
void write_atomically(const std::string& path,
                      const std::function<void(const std::string& tmp)>& write);
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace slamnav
