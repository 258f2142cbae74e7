#include "base/AvailableMemory.h"

#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace pillow
{

namespace
{

// The value in bytes of a "Key:   N kB" line of /proc/meminfo, or -1.
double meminfoBytes(const std::string& key)
{
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line))
    if (line.compare(0, key.size() + 1, key + ":") == 0)
    {
      std::istringstream fields(line.substr(key.size() + 1));
      double kb = -1;
      if (fields >> kb && kb >= 0)
        return kb * 1024.0;
      return -1;
    }
  return -1;
}

} // namespace

double availableMemoryBytes()
{
  const double bytes = meminfoBytes("MemAvailable");
  return bytes < 0 ? std::numeric_limits<double>::infinity() : bytes;
}

} // namespace pillow
