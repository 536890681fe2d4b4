// fragmesh: the viewer. fragmesh [PATH] [--labels FILE] [--series UID] [--workspace FILE]
// [--screenshots DIR]
// PATH is a DICOM folder, a volume file or phantom:KIND. --screenshots saves one PNG per view mode
// of PATH into DIR and quits (the docs' screenshots are made this way).
#include "app/cli/Version.h"
#include "core/pipeline/ProcessMemory.h"
#include "ui/MainWindow.h"
#include "ui/SurfaceFormat.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <QTimer>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  fm::keepFreedMemoryForReuse();
  // Before QApplication: Qt makes every context from the default format, and VTK needs 3.2 core.
  fm::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName("FragMesh");
  QApplication::setApplicationVersion(FRAGMESH_VERSION);

  QCommandLineParser parser;
  parser.setApplicationDescription("Closed triangle meshes of bone fragments from CT");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("PATH", "DICOM folder, volume file or phantom:KIND", "[PATH]");
  QCommandLineOption labels("labels", "Fragment label map on the study's grid.", "FILE");
  QCommandLineOption series("series", "The DICOM series to load (default: the largest).", "UID");
  QCommandLineOption workspace("workspace", "Open a saved workspace (instead of PATH).", "FILE");
  QCommandLineOption screenshots("screenshots", "Save one PNG per view mode into DIR, then quit.",
                                 "DIR");
  parser.addOption(labels);
  parser.addOption(series);
  parser.addOption(workspace);
  parser.addOption(screenshots);
  parser.process(app);

  try {
    fm::ui::MainWindow window;
    window.setVersionText(QString::fromStdString(fm::versionText("fragmesh")));
    window.show();
    const QStringList args = parser.positionalArguments();
    if (parser.isSet(workspace))
      window.loadWorkspaceFrom(parser.value(workspace).toStdString());
    else if (args.isEmpty() && !parser.isSet(screenshots))
      // Nothing asked for: the moment to offer what a crashed session left.
      QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
    if (!args.isEmpty())
      window.controller().open(args.first(), parser.value(labels), parser.value(series));
    if (parser.isSet(screenshots)) {
      if (args.isEmpty()) {
        std::fprintf(stderr, "fragmesh: --screenshots needs a PATH\n");
        return 1;
      }
      QTimer::singleShot(0, &window, [&] {
        if (!window.controller().waitForIdle() || !window.document().hasResults()) {
          std::fprintf(stderr, "fragmesh: %s could not be meshed\n", qPrintable(args.first()));
          QApplication::exit(1);
          return;
        }
        window.saveModeScreenshots(parser.value(screenshots).toStdString());
        QApplication::quit();
      });
    }
    return app.exec();
  } catch (const std::exception& e) {
    // The controller reports pipeline errors in dialogs; this is for what escapes (a bug).
    std::fprintf(stderr, "fragmesh: internal error: %s\n", e.what());
    return 2;
  }
}
