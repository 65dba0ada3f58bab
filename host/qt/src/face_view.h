#pragma once
/// \file face_view.h
/// The QML item `FaceView`: a take's face drawn under the Qt Quick scene, in Qt's own
/// Vulkan frame. The GUI thread owns the take and its properties (the frame shown, the
/// method); while Qt synchronises (the GUI thread blocked) the frame is solved, and on Qt's
/// render thread the face's renderer records the deformation before Qt's render pass and
/// the draw inside it.
#include <QQuickItem>
#include <QQuickWindow>
#include <QStringList>

#include <atomic>
#include <memory>
#include <mutex>

#include <facedrive/preview/preview_renderer.h>
#include <facedrive/runtime/frame_params.h>

#include "pose_source.h"

namespace fd::qt {

class FaceRenderer;

/// Counts of the frames drawn: a test reads them at exit.
struct FaceViewCounts {
    long framesDrawn = 0;
    long steadyFrames = 0;  ///< drawn after the renderer was made and the upload freed (their allocations are counted)
    std::string error;      ///< the first failure, if any
};

class FaceView : public QQuickItem {
    Q_OBJECT
    Q_PROPERTY(int frame READ frame WRITE setFrame NOTIFY frameChanged)
    Q_PROPERTY(int frameCount READ frameCount NOTIFY takeChanged)
    Q_PROPERTY(double rateHz READ rateHz NOTIFY takeChanged)
    Q_PROPERTY(QString method READ method WRITE setMethod NOTIFY methodChanged)
    Q_PROPERTY(QStringList methods READ methods NOTIFY takeChanged)
    Q_PROPERTY(QString error READ error NOTIFY errorChanged)

public:
    FaceView();
    ~FaceView() override;

    /// Where its poses come from; it must outlive the view.
    void setSource(PoseSource* source);
    int frame() const { return m_frame; }
    void setFrame(int frame);
    int frameCount() const { return m_source ? m_source->frameCount() : 0; }
    double rateHz() const { return m_source ? m_source->rateHz() : 30.0; }
    QString method() const { return m_source ? QString::fromStdString(m_source->method()) : QString(); }
    void setMethod(const QString& method);
    QStringList methods() const;
    QString error() const { return m_error; }
    /// Read on the GUI thread once the render thread has stopped (or between frames).
    FaceViewCounts counts() const;

signals:
    void frameChanged();
    void methodChanged();
    void takeChanged();
    void errorChanged();
    /// A frame was drawn (emitted on the render thread).
    void frameDrawn(int takeFrame);

private slots:
    void attach(QQuickWindow* window);
    void synchronise();
    void beforeRenderPass();
    void insideRenderPass();
    void releaseRenderer();

private:
    void releaseResources() override;
    /// A failure on the render thread: reported (error(), counts()) and the face no longer drawn.
    void fail(const std::string& message);

    PoseSource* m_source = nullptr;
    int m_frame = 0;
    QString m_error;
    // The render thread's side, touched by the GUI thread only during synchronise().
    std::unique_ptr<FaceRenderer> m_renderer;
    FrameParams m_params;
    preview::PreviewCamera m_camera;
    VkRect2D m_area{};
    int m_solvedFrame = -1;
    std::atomic<bool> m_failed{false};  // a failure stops the face's drawing
    mutable std::mutex m_countsMutex;
    FaceViewCounts m_counts;
};

}  // namespace fd::qt
