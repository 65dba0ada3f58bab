// The face under a Qt Quick UI: FaceView draws it in Qt's own Vulkan frame; the bar below
// scrubs the take, plays it and switches the method.
import QtQuick
import QtQuick.Controls.Basic
import QtQuick.Layouts
import Facedrive

Item {
    id: root
    property alias face: face
    property bool playing: true

    FaceView {
        id: face
        objectName: "face"
        anchors.fill: parent
    }

    Timer {
        interval: 1000 / face.rateHz
        repeat: true
        running: root.playing && face.frameCount > 1
        onTriggered: face.frame = (face.frame + 1) % face.frameCount
    }

    Rectangle {
        id: bar
        objectName: "bar"
        anchors { left: parent.left; right: parent.right; bottom: parent.bottom }
        height: 48
        color: "#cc202328"
        RowLayout {
            anchors.fill: parent
            anchors.margins: 8
            spacing: 8
            Button {
                text: root.playing ? "Pause" : "Play"
                onClicked: root.playing = !root.playing
            }
            Slider {
                objectName: "scrub"
                Layout.fillWidth: true
                from: 0
                to: Math.max(0, face.frameCount - 1)
                stepSize: 1
                value: face.frame
                onMoved: { root.playing = false; face.frame = value }
            }
            Label {
                color: "white"
                text: face.frame + " / " + face.frameCount
            }
            ComboBox {
                objectName: "method"
                model: face.methods
                currentIndex: face.methods.indexOf(face.method)
                onActivated: face.method = currentText
            }
        }
    }

    Label {
        anchors.centerIn: parent
        visible: face.error.length > 0
        color: "#ff8080"
        text: face.error
        wrapMode: Text.Wrap
        width: parent.width * 0.8
    }
}
