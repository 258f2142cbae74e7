// Plain log lines where stderr is no terminal. VTK's logger (loguru) colours what it prints
// whenever TERM names a colour terminal, also into a pipe or a file, where the escape codes are
// noise; on load of the plugin's filters, colour is kept only for a terminal.
#include <vtk_loguru.h>

#include <unistd.h>

namespace
{
const bool plainWhenPiped = [] {
  if (!isatty(STDERR_FILENO))
    vtkloguru::g_colorlogtostderr = false;
  return true;
}();
} // namespace
