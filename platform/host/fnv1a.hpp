// FNV-1a, 64 bits, as 16 hex digits: a stable name for a text (a sweep point's folder, a file
// named by its contents, a cached frame; std::hash may differ between builds).
#pragma once
#include <string>

namespace orbvp {

std::string fnv1a(const std::string& text);

}  // namespace orbvp
