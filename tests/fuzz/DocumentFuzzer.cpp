// libFuzzer target: the editor's document in the whole window (offscreen), under an edit script
// the fuzzer writes. An input is [project text] NUL [edit bytes]: the project text goes through
// the editor's loader (a text that does not load picks an example by its first byte instead), the
// edit bytes drive the monkey's steps (tests/widgets/Monkey.h: every command the canvas and the
// panels push, undo, redo, real mouse drags), one byte-driven choice at a time. Broken rules
// abort: an analysis with a NaN or infinity or a degenerate one without a reason, a save to
// memory that does not load back to the same grasp, undo-all that does not give the loaded
// grasp back, a crash or undefined behaviour (AddressSanitizer and UBSan). docs/fuzzing.md.
#include "../widgets/Monkey.h"

#include "document/GraspDocument.h"
#include "io/ProjectFile.h"
#include "window/FileController.h"
#include "window/MainWindow.h"

#include <QApplication>
#include <QUndoStack>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace prehensile;
using namespace prehensile::widgets;

namespace {

/// The monkey's choices from the fuzzer's bytes, a byte or two per choice (written here rather
/// than clang's FuzzedDataProvider so that the replay of regressions builds with any compiler);
/// when they run out, the script ends.
class BytesRandom {
public:
    BytesRandom(const std::uint8_t* data, std::size_t size) : data_(data), left_(size) {}
    std::size_t remaining() const { return left_; }
    int uniformInt(int lo, int hi)
    {
        const auto range = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo);
        return range == 0 ? lo : lo + static_cast<int>(take(range < 256 ? 1 : 2) % (range + 1));
    }
    double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(take(2)) / 65535.0; }
    double normal(double sigma) { return sigma * uniform(-3.0, 3.0); }

private:
    std::uint64_t take(int bytes)
    {
        std::uint64_t v = 0;
        for (int k = 0; k < bytes && left_ > 0; ++k, --left_) {
            v = (v << 8) | *data_++;
        }
        return v;
    }
    const std::uint8_t* data_;
    std::size_t left_;
};

struct Harness {
    std::unique_ptr<QApplication> app;
    std::unique_ptr<MainWindow> window;
    std::vector<Grasp> examples;
};

/// Lives as long as the process and is never destroyed: Qt's own statics are gone by the time
/// exit handlers would run a window's destructor.
Harness& harness()
{
    static Harness* h = new Harness;
    return *h;
}

[[noreturn]] void broken(const std::string& rule)
{
    std::fprintf(stderr, "broken: %s\n", rule.c_str());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    Harness& h = harness();
    h.app = std::make_unique<QApplication>(*argc, *argv);
    QApplication::setOrganizationName(QStringLiteral("PrehensileFuzz"));
    for (const auto& entry : std::filesystem::directory_iterator(PREHENSILE_SOURCE_DIR "/projects")) {
        if (entry.path().string().ends_with(".grasp.json")) {
            LoadResult r = loadProjectFile(entry.path().string());
            if (r.ok()) {
                h.examples.push_back(*r.grasp);
            }
        }
    }
    if (h.examples.empty()) {
        broken("no example project loads from " PREHENSILE_SOURCE_DIR "/projects");
    }
    h.window = std::make_unique<MainWindow>();
    h.window->files()->setInteractive(false);
    h.window->resize(1280, 800);
    h.window->show();
    QApplication::processEvents();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    Harness& h = harness();
    const std::string input(reinterpret_cast<const char*>(data), size);
    const std::size_t nul = input.find('\0');
    const std::string text = input.substr(0, nul);
    const std::string edits = nul == std::string::npos ? std::string() : input.substr(nul + 1);

    const LoadResult loaded = parseProject(text);
    const Grasp start = loaded.ok()
                            ? *loaded.grasp
                            : h.examples[(text.empty() ? 0u : static_cast<unsigned char>(text[0])) % h.examples.size()];
    GraspDocument& doc = *h.window->document();
    doc.reset(start);
    doc.undoStack()->clear();
    BytesRandom random(reinterpret_cast<const std::uint8_t*>(edits.data()), edits.size());
    test::Monkey<BytesRandom> monkey(*h.window, random);
    for (int step = 0; step < 64 && random.remaining() > 0; ++step) {
        QUndoStack* stack = doc.undoStack();
        switch (random.uniformInt(0, 9)) {
        case 0:
            if (stack->canUndo()) {
                stack->undo();
            }
            break;
        case 1:
            if (stack->canRedo()) {
                stack->redo();
            }
            break;
        default:
            monkey.step();
            break;
        }
        doc.recomputeNow();
        if (const QString why = test::badAnalysis(doc.analysis()); !why.isEmpty()) {
            broken("analysis after step " + std::to_string(step) + ": " + why.toStdString());
        }
    }
    QApplication::processEvents(); // the batched views, the layout checks, a repaint
    (void)h.window->grab();
    // Save to memory: the text loads back to the same grasp and saves to the same bytes.
    const std::string saved = serializeProject(doc.grasp());
    const LoadResult back = parseProject(saved);
    if (!back.ok()) {
        broken("the edited grasp saves to a text that does not load: " + back.error.message);
    }
    if (!(*back.grasp == doc.grasp()) || serializeProject(*back.grasp) != saved) {
        broken("the edited grasp does not round-trip through its saved text");
    }
    while (doc.undoStack()->canUndo()) {
        doc.undoStack()->undo();
    }
    if (!(doc.grasp() == start)) {
        broken("undoing every edit does not give the loaded grasp back");
    }
    return 0;
}
