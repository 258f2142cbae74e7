// JSON text of numbers and strings for the one-line objects the command line prints
// (round-trip precision; non-finite numbers become null).
#pragma once

#include <string>

namespace pillow
{

std::string jsonNumber(double v);

std::string jsonString(const std::string& s);

} // namespace pillow
