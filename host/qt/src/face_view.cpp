#include "face_view.h"

#include <QRunnable>
#include <QSGRendererInterface>
#include <QVulkanInstance>

#include <algorithm>

#include <facedrive/preview/preview_colors.h>

#include "allocation_count.h"
#include "driver_boundary.h"
#include "face_renderer.h"

namespace fd::qt {
namespace {

/// Frees the renderer on the render thread (QQuickItem::releaseResources' contract).
class ReleaseRenderer : public QRunnable {
public:
    explicit ReleaseRenderer(std::unique_ptr<FaceRenderer> renderer) : m_renderer(std::move(renderer)) {}
    void run() override { m_renderer.reset(); }

private:
    std::unique_ptr<FaceRenderer> m_renderer;
};

template <class T>
T resource(QQuickWindow* window, QSGRendererInterface::Resource which) {
    return *static_cast<T*>(window->rendererInterface()->getResource(window, which));
}

}  // namespace

FaceView::FaceView() { connect(this, &QQuickItem::windowChanged, this, &FaceView::attach); }
FaceView::~FaceView() = default;

void FaceView::setSource(PoseSource* source) {
    m_source = source;
    emit takeChanged();
    emit methodChanged();
}

void FaceView::setFrame(int frame) {
    frame = std::clamp(frame, 0, std::max(0, frameCount() - 1));
    if (frame == m_frame) return;
    m_frame = frame;
    emit frameChanged();
    if (window()) window()->update();
}

void FaceView::setMethod(const QString& method) {
    if (!m_source || method == this->method()) return;
    if (auto used = m_source->useMethod(method.toStdString()); !used) {  // the face goes on with the method it had
        m_error = QString::fromStdString(used.error().message);
        emit errorChanged();
        return;
    }
    if (!m_error.isEmpty() && !m_failed) {
        m_error.clear();
        emit errorChanged();
    }
    emit methodChanged();
    if (window()) window()->update();
}

QStringList FaceView::methods() const {
    QStringList names;
    if (m_source)
        for (const std::string& m : m_source->methods()) names << QString::fromStdString(m);
    return names;
}

FaceViewCounts FaceView::counts() const {
    std::lock_guard<std::mutex> lock(m_countsMutex);
    return m_counts;
}

void FaceView::attach(QQuickWindow* window) {
    if (!window) return;
    window->setColor(QColor::fromRgbF(preview::kPreviewBackground.x(), preview::kPreviewBackground.y(), preview::kPreviewBackground.z()));
    connect(window, &QQuickWindow::beforeSynchronizing, this, &FaceView::synchronise, Qt::DirectConnection);
    connect(window, &QQuickWindow::beforeRendering, this, &FaceView::beforeRenderPass, Qt::DirectConnection);
    connect(window, &QQuickWindow::beforeRenderPassRecording, this, &FaceView::insideRenderPass, Qt::DirectConnection);
    connect(window, &QQuickWindow::sceneGraphInvalidated, this, &FaceView::releaseRenderer, Qt::DirectConnection);
}

void FaceView::synchronise() {
    // The render thread, the GUI thread blocked: the item's state is read and the frame solved here.
    if (!m_source || !window() || m_failed) return;
    const qreal dpr = window()->effectiveDevicePixelRatio();
    const QPointF origin = mapToScene(QPointF(0, 0)) * dpr;
    const int w = std::max(1, static_cast<int>(width() * dpr)), h = std::max(1, static_cast<int>(height() * dpr));
    if (static_cast<int>(m_area.extent.width) != w || static_cast<int>(m_area.extent.height) != h) {
        const RigRuntime& rig = m_source->rig();
        const Eigen::Vector3f lower = rig.mesh.vertices.colwise().minCoeff().cast<float>(), upper = rig.mesh.vertices.colwise().maxCoeff().cast<float>();
        m_camera = preview::framedCamera("front", lower, upper, w, h);
    }
    m_area = {{static_cast<int32_t>(origin.x()), static_cast<int32_t>(origin.y())}, {static_cast<uint32_t>(w), static_cast<uint32_t>(h)}};
    std::optional<CountAllocations> counting;
    if (m_counts.steadyFrames > 0) counting.emplace();
    auto posed = m_source->pose(m_frame, m_params);
    counting.reset();
    if (!posed) return fail(posed.error().message);
    if (*posed) m_solvedFrame = m_frame;
}

void FaceView::beforeRenderPass() {
    QQuickWindow* win = window();
    if (!m_source || !win || m_solvedFrame < 0 || m_failed) return;
    if (win->rendererInterface()->graphicsApi() != QSGRendererInterface::Vulkan)
        return fail("Qt Quick is not rendering with Vulkan (run with QSG_RHI_BACKEND=vulkan)");
    const QQuickWindow::GraphicsStateInfo& state = win->graphicsStateInfo();
    if (!m_renderer) {
        auto* instance = static_cast<QVulkanInstance*>(win->rendererInterface()->getResource(win, QSGRendererInterface::VulkanInstanceResource));
        BorrowedVulkan vulkan;
        vulkan.context.instance = instance->vkInstance();
        // Through the driver boundary: what the driver allocates while recording is not counted as facedrive's.
        vulkan.context.getInstanceProcAddr =
            boundaryGetInstanceProcAddr(reinterpret_cast<PFN_vkGetInstanceProcAddr>(instance->getInstanceProcAddr("vkGetInstanceProcAddr")));
        vulkan.context.physicalDevice = resource<VkPhysicalDevice>(win, QSGRendererInterface::PhysicalDeviceResource);
        vulkan.context.device = resource<VkDevice>(win, QSGRendererInterface::DeviceResource);
        vulkan.renderPass = resource<VkRenderPass>(win, QSGRendererInterface::RenderPassResource);
        vulkan.samples = static_cast<VkSampleCountFlagBits>(std::max(1, win->format().samples()));
        vulkan.framesInFlight = static_cast<uint32_t>(std::max(1, state.framesInFlight));
        auto made = FaceRenderer::create(vulkan, m_source->rig());
        if (!made) return fail(made.error().message);
        m_renderer = std::move(*made);
        wrapVolkRecordingCalls();
    }
    const uint32_t slot = static_cast<uint32_t>(state.currentFrameSlot);
    win->beginExternalCommands();
    const VkCommandBuffer cmd = resource<VkCommandBuffer>(win, QSGRendererInterface::CommandListResource);
    Result<void> updated;
    {
        std::optional<CountAllocations> counting;  // facedrive's calls alone, not Qt's around them
        if (m_counts.steadyFrames > 0) counting.emplace();
        updated = m_renderer->update(slot, m_params);
        if (updated) m_renderer->recordDeformation(cmd, slot);
    }
    win->endExternalCommands();
    if (!updated) fail(updated.error().message);
}

void FaceView::insideRenderPass() {
    QQuickWindow* win = window();
    if (!m_renderer || !win || m_failed) return;
    win->beginExternalCommands();
    const VkCommandBuffer cmd = resource<VkCommandBuffer>(win, QSGRendererInterface::CommandListResource);
    {
        std::optional<CountAllocations> counting;
        if (m_counts.steadyFrames > 0) counting.emplace();
        m_renderer->recordDraw(cmd, m_area, m_camera);
        m_renderer->frameRecorded();
    }
    win->endExternalCommands();
    std::lock_guard<std::mutex> lock(m_countsMutex);
    ++m_counts.framesDrawn;
    // Steady: the renderer made and the upload's staging freed (after the frames in flight).
    if (m_counts.framesDrawn > win->graphicsStateInfo().framesInFlight + 1) ++m_counts.steadyFrames;
    emit frameDrawn(m_solvedFrame);
}

void FaceView::releaseRenderer() { m_renderer.reset(); }

void FaceView::releaseResources() {
    if (window() && m_renderer) window()->scheduleRenderJob(new ReleaseRenderer(std::move(m_renderer)), QQuickWindow::BeforeSynchronizingStage);
}

void FaceView::fail(const std::string& message) {
    {
        std::lock_guard<std::mutex> lock(m_countsMutex);
        if (m_counts.error.empty()) m_counts.error = message;
    }
    m_failed = true;
    QMetaObject::invokeMethod(
        this,
        [this, message] {
            m_error = QString::fromStdString(message);
            emit errorChanged();
        },
        Qt::QueuedConnection);
}

}  // namespace fd::qt
