// fragmesh-cli: the headless FragMesh. Every error reaches the user here, once, as one message.
#include "Commands.h"
#include "Version.h"

#include "core/geometry/Error.h"
#include "core/pipeline/ProcessMemory.h"

#include <itkMacro.h>

#include <iostream>

int main(int argc, char** argv) {
  fm::keepFreedMemoryForReuse();
  CLI::App app{"FragMesh: compact, closed triangle meshes of bone fragments from CT"};
  app.set_version_flag("--version", fm::versionText("fragmesh-cli"));
  app.require_subcommand(1);
  fm::cli::addInfoCommand(app);
  fm::cli::addPhantomCommand(app);
  fm::cli::addSegmentCommand(app);
  fm::cli::addContoursCommand(app);
  fm::cli::addMeshCommand(app);
  fm::cli::addBenchCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const fm::cli::PartialResult& e) {
    std::cerr << "fragmesh-cli: " << e.what() << "\n";
    return 3;
  } catch (const fm::Error& e) {
    std::cerr << "fragmesh-cli: error: " << e.what() << "\n";
    return 1;
  } catch (const itk::ExceptionObject& e) {
    std::cerr << "fragmesh-cli: error: " << e.GetDescription() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "fragmesh-cli: error: out of memory; crop or downsample the study\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "fragmesh-cli: internal error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
