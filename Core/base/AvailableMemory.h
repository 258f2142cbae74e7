// The memory this machine can give a run now, from Linux's /proc/meminfo (MemAvailable: free
// memory plus the caches the kernel can drop, without swapping).
#pragma once

namespace pillow
{

/// MemAvailable in bytes; infinity where /proc/meminfo cannot say (no limit is then applied).
double availableMemoryBytes();

} // namespace pillow
