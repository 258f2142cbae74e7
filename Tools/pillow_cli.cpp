// pillow-cli: plain C++ commands of the `pillow` script that need no ParaView.
//   pillow-cli check SOLIDS.xml   prints the contract's `quality` JSON object of the solids.
// Bad input: one line "pillow: <file>: <problem>" on stderr and exit code 2.
#include "GismoXml.h"
#include "Quality.h"

#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>

namespace
{

int usage(const std::string& problem)
{
  std::cerr << "pillow: " << problem << " (usage: pillow check SOLIDS.xml)\n";
  return 2;
}

int check(int argc, char** argv)
{
  if (argc < 3)
    return usage("check needs a solids file");
  const std::string path = argv[2];
  for (int i = 3; i < argc; ++i)
  {
    // The fitting error needs each mesh vertex's parameters from the pipeline's cube map,
    // which a bare tet mesh does not carry; `pillow run` reports it instead.
    if (std::strcmp(argv[i], "--mesh") == 0)
      return usage("check: --mesh is not supported yet; `pillow run` reports the fitting error");
    return usage(std::string("check: unknown argument '") + argv[i] + "'");
  }
  try
  {
    const pillow::MultiPatch mp = pillow::readGismoXml(path);
    std::cout << pillow::qualityJson(pillow::assessQuality(mp.patches)) << "\n";
    return 0;
  }
  catch (const std::exception& e)
  {
    std::string msg = e.what();
    if (msg.rfind(path + ": ", 0) != 0)
      msg = path + ": " + msg;
    std::cerr << "pillow: " << msg << "\n";
    return 2;
  }
}

} // namespace

int main(int argc, char** argv)
{
  if (argc >= 2 && std::strcmp(argv[1], "check") == 0)
    return check(argc, argv);
  return usage(argc < 2 ? "no command" : std::string("unknown command '") + argv[1] + "'");
}
