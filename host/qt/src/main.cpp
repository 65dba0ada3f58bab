// facedrive-qt: a take's face (from a file, or live over OSC) in a Qt Quick window that
// renders through Vulkan. Qt owns the instance, the device, the queue, the command buffers
// and the render pass; facedrive borrows them (face_view.h, face_renderer.h). With --grab
// it shows one frame, saves the window's image as Qt grabs it and exits; with --seconds it
// plays for that long. A JSON summary at exit: frames drawn, facedrive's allocations in the
// steady frames (and that the counter counts), the validation layer's messages, the live
// frames applied.
#include <QCommandLineParser>
#include <QGuiApplication>
#include <QQmlEngine>
#include <QQuickItem>
#include <QQuickView>
#include <QTimer>
#include <QVersionNumber>
#include <QVulkanInstance>

#include <cstdio>
#include <string>
#include <vector>

#include <facedrive/core/quoted_text.h>

#include "allocation_count.h"
#include "face_view.h"
#include "live_source.h"
#include "take_player.h"

namespace {

std::vector<std::string> validationMessages;

bool onValidationMessage(VkDebugReportFlagsEXT, VkDebugReportObjectTypeEXT, uint64_t, size_t, int32_t, const char* prefix, const char* message) {
    validationMessages.push_back(std::string(prefix ? prefix : "") + ": " + (message ? message : ""));
    std::fprintf(stderr, "facedrive-qt: validation: %s\n", fd::printable(validationMessages.back()).c_str());
    return true;  // counted and printed here, not again by Qt
}

int fail(const std::string& message) {
    std::fprintf(stderr, "facedrive-qt: error: %s\n", fd::printable(message).c_str());
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    QGuiApplication app(argc, argv);
    QCoreApplication::setApplicationName("facedrive-qt");
    QCommandLineParser cli;
    cli.setApplicationDescription("A take's face under a Qt Quick UI, deformed by facedrive inside Qt's own Vulkan frame");
    cli.addHelpOption();
    const QCommandLineOption rigOption("rig", "The rig (a baked .fdrig, or a rig file).", "RIG");
    const QCommandLineOption mocapOption("mocap", "The capture to play (.c3d, .trc, .csv).", "CAPTURE");
    const QCommandLineOption listenOption("listen", "Instead of --mocap: markers live over OSC/UDP (facedrive stream, a tracker).", "udp://HOST:PORT");
    const QCommandLineOption methodOption("method", "The method to start with (default: the rig's).", "METHOD");
    const QCommandLineOption sizeOption("size", "The window's size in pixels (default 720x720).", "WxH", "720x720");
    const QCommandLineOption frameOption("frame", "Start paused at this frame.", "N");
    const QCommandLineOption grabOption("grab", "Show --frame, save the window as Qt grabs it (PNG) and exit.", "PNG");
    const QCommandLineOption secondsOption("seconds", "Play for this long, then exit.", "S");
    const QCommandLineOption validationOption("validation", "The Vulkan validation layer on; its messages are counted in the summary.");
    cli.addOptions({rigOption, mocapOption, listenOption, methodOption, sizeOption, frameOption, grabOption, secondsOption, validationOption});
    cli.process(app);
    if (!cli.isSet(rigOption) || cli.isSet(mocapOption) == cli.isSet(listenOption)) return fail("--rig, and --mocap or --listen, are required (--help)");
    const QStringList size = cli.value(sizeOption).split('x');
    const int width = size.value(0).toInt(), height = size.value(1).toInt();
    if (size.size() != 2 || width < 16 || height < 16) return fail("--size: '" + cli.value(sizeOption).toStdString() + "' is not WxH of at least 16x16");

    const std::string rig = cli.value(rigOption).toStdString(), method = cli.value(methodOption).toStdString();
    std::unique_ptr<fd::qt::PoseSource> source;
    fd::qt::LiveSource* live = nullptr;
    if (cli.isSet(listenOption)) {
        auto opened = fd::qt::LiveSource::open(rig, cli.value(listenOption).toStdString(), method);
        if (!opened) return fail(opened.error().message);
        live = opened->get();
        source = std::move(*opened);
    } else {
        auto opened = fd::qt::TakePlayer::open(rig, cli.value(mocapOption).toStdString(), method);
        if (!opened) return fail(opened.error().message);
        source = std::move(*opened);
    }

    QVulkanInstance vulkan;
    vulkan.setApiVersion(QVersionNumber(1, 2));  // facedrive's shaders are SPIR-V 1.3 (Vulkan 1.1); Qt's own calls need 1.1 too
    if (cli.isSet(validationOption)) {
        vulkan.setLayers({"VK_LAYER_KHRONOS_validation"});
        if (vulkan.supportedExtensions().contains(QByteArrayLiteral("VK_EXT_debug_report"))) vulkan.setExtensions({"VK_EXT_debug_report"});
        vulkan.installDebugOutputFilter(onValidationMessage);
    }
    if (!vulkan.create()) return fail("no Vulkan instance (VkResult " + std::to_string(vulkan.errorCode()) + ")");
    if (cli.isSet(validationOption) && !vulkan.layers().contains("VK_LAYER_KHRONOS_validation"))
        return fail("--validation: the Vulkan validation layer is not installed (Debian: vulkan-validationlayers)");

    // The allocation counter must count: one allocation in a counted scope, then the baseline.
    const uint64_t beforeProbe = fd::qt::countedAllocations();
    {
        fd::qt::CountAllocations probe;
        std::vector<int> one(16);
    }
    const uint64_t baseline = fd::qt::countedAllocations();
    const bool counterCounts = baseline == beforeProbe + 1;

    QQuickWindow::setGraphicsApi(QSGRendererInterface::Vulkan);
    qmlRegisterType<fd::qt::FaceView>("Facedrive", 1, 0, "FaceView");
    long framesDrawn = 0, steadyFrames = 0, allocations = 0, liveApplied = -1;
    int status = 0;
    {
        QQuickView view;
        view.setVulkanInstance(&vulkan);
        view.setResizeMode(QQuickView::SizeRootObjectToView);
        view.resize(width, height);
        view.setSource(QUrl("qrc:/facedrive/Main.qml"));
        if (view.status() != QQuickView::Ready) return fail("Main.qml did not load");
        auto* face = view.rootObject()->findChild<fd::qt::FaceView*>("face");
        face->setSource(source.get());
        QTimer frames;  // live: a frame every 1/120 s shows what has arrived (Qt draws on demand)
        if (live) {
            QObject::connect(&frames, &QTimer::timeout, &view, &QQuickWindow::update);
            frames.start(8);
        }
        if (cli.isSet(frameOption)) {
            view.rootObject()->setProperty("playing", false);
            face->setFrame(cli.value(frameOption).toInt());
        }
        const std::string grab = cli.value(grabOption).toStdString();
        if (!grab.empty()) {
            // Grab once the frame asked for has been drawn a few times (the upload done).
            auto shown = std::make_shared<int>(0);
            QObject::connect(
                face, &fd::qt::FaceView::frameDrawn, &app,
                [&, shown](int frame) {
                    if (frame != face->frame() || ++*shown < 4) return view.update();  // Qt draws on demand: ask again
                    if (*shown > 4) return;
                    const QImage image = view.grabWindow();
                    if (image.isNull() || !image.save(QString::fromStdString(grab), "PNG"))
                        status = fail(grab + ": the window's image could not be grabbed or saved");
                    app.quit();
                },
                Qt::QueuedConnection);
        }
        if (cli.isSet(secondsOption)) QTimer::singleShot(static_cast<int>(1000 * cli.value(secondsOption).toDouble()), &app, &QGuiApplication::quit);
        QTimer::singleShot(120000, &app, [&] {
            status = fail("timed out after 120 s");
            app.quit();
        });
        view.show();
        if (int code = app.exec(); code != 0 && status == 0) status = code;
        const fd::qt::FaceViewCounts counts = face->counts();
        if (!counts.error.empty()) status = fail(counts.error);
        framesDrawn = counts.framesDrawn, steadyFrames = counts.steadyFrames, allocations = static_cast<long>(fd::qt::countedAllocations() - baseline);
        if (live) liveApplied = live->counts().applied;
    }  // the window, its scene graph and Qt's device go here: the layer reports what was left alive
    std::printf(
        "{\"frames_drawn\":%ld,\"steady_frames\":%ld,\"facedrive_allocations_in_steady_frames\":%ld,\"allocation_counter_counts\":%s,"
        "\"validation_messages\":%zu%s}\n",
        framesDrawn, steadyFrames, allocations, counterCounts ? "true" : "false", validationMessages.size(),
        liveApplied >= 0 ? (",\"live_frames_applied\":" + std::to_string(liveApplied)).c_str() : "");
    return status != 0 ? status : (validationMessages.empty() ? 0 : 1);
}
