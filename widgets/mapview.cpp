#include "mapview.h"

#include "mappainter.h"
#include "mappersource.h"
#include "mapviewmodel.h"
#include "mapviewport.h"
#include "mapwriter.h"
#include "snapshotsource.h"

#include <QKeyEvent>
#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <cmath>

namespace radar::widgets {

namespace {
constexpr int kRefreshMs = 16;           // ~60 Hz, the display rate whatever the frame rate
constexpr double kWheelStep = 1.0015;    // per wheel unit: 120 units (one notch) = x1.2
// What one refresh may spend on redrawing changed tiles (a tile is ~0.1 ms): a fast drive
// changes more tiles per refresh than that, and the rest follow in the next refreshes.
constexpr PollBudget kRefreshBudget{64, 4.0};
} // namespace

MapView::MapView(QWidget *parent)
    : QWidget(parent), m_model(std::make_unique<MapViewModel>()), m_viewport(std::make_unique<MapViewport>())
{
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(200, 150);
    setAttribute(Qt::WA_OpaquePaintEvent); // everything is painted, background included
    m_viewport->setSize(size());
    m_timer.setInterval(kRefreshMs);
    connect(&m_timer, &QTimer::timeout, this, &MapView::refresh);
    m_timer.start();
}

MapView::~MapView() = default;

void MapView::setMapper(std::shared_ptr<const mapping::Mapper> mapper)
{
    setSource(mapper ? std::make_shared<MapperSource>(std::move(mapper)) : nullptr);
}

void MapView::setSnapshot(std::shared_ptr<const mapping::MapSnapshot> snapshot)
{
    setSource(snapshot ? std::make_shared<SnapshotSource>(std::move(snapshot)) : nullptr);
}

void MapView::setSource(std::shared_ptr<MapSource> source)
{
    m_model->setSource(std::move(source));
    m_fitted = false;
    m_dirty = true;
    refresh();
}

void MapView::clear() { setSource(nullptr); }

void MapView::setRobot(const MapRobot &robot)
{
    m_model->setRobot(robot);
    if (m_follow && robot.valid)
        m_viewport->centreOn({robot.x, robot.y});
    m_dirty = true;
}

void MapView::setTargetRanges(const std::vector<double> &rangesM)
{
    m_model->setTargetRanges(rangesM);
    m_dirty = true;
}

void MapView::setLayerVisible(MapLayer layer, bool visible)
{
    if (m_model->isLayerVisible(layer) == visible)
        return;
    m_model->setLayerVisible(layer, visible);
    m_dirty = true;
    emit layersChanged(m_model->layers());
}

bool MapView::isLayerVisible(MapLayer layer) const { return m_model->isLayerVisible(layer); }

MapLayers MapView::layers() const { return m_model->layers(); }

QString MapView::layerName(MapLayer layer)
{
    switch (layer) {
    case MapLayer::Occupancy: return tr("Occupancy");
    case MapLayer::PMin: return tr("Confidence bound p_min");
    case MapLayer::Normals: return tr("Normals");
    case MapLayer::Scanned: return tr("Scanned directions");
    case MapLayer::Trajectory: return tr("Trajectory");
    case MapLayer::Robot: return tr("Robot and sensor cone");
    case MapLayer::Targets: return tr("Targets");
    case MapLayer::Grid: return tr("Metric grid");
    }
    return {};
}

void MapView::setFollowRobot(bool follow)
{
    if (m_follow == follow)
        return;
    m_follow = follow;
    const MapRobot r = m_model->robot();
    if (follow && r.valid)
        m_viewport->centreOn({r.x, r.y});
    m_dirty = true;
    emit followRobotChanged(follow);
}

void MapView::setAutoRefresh(bool on)
{
    if (on)
        m_timer.start();
    else
        m_timer.stop();
}

void MapView::refresh() { refreshWithin(kRefreshBudget); }

void MapView::refreshWithin(const PollBudget &budget)
{
    if (m_model->poll(budget)) {
        m_dirty = true;
        // Until the user zooms or pans, the growing map stays whole in view (a drive's first
        // frames would otherwise fix the zoom on a few metres).
        const QRectF content = m_model->hasMap() ? m_model->contentRect() : QRectF();
        if (!m_userView && !m_follow && !content.isEmpty() && content != m_fittedRect) {
            m_fitted = true;
            fitToMap();
        }
        const MapRobot r = m_model->robot();
        if (m_follow && r.valid)
            m_viewport->centreOn({r.x, r.y});
    }
    if (m_dirty)
        update();
}

void MapView::fitToMap()
{
    m_viewport->setSize(size()); // a hidden widget's size changes before its resize event
    const QRectF r = m_model->contentRect();
    if (!r.isEmpty())
        m_viewport->fit(r);
    m_fittedRect = r;
    m_userView = false; // F (fit) hands the view back to the automatic fit
    viewChanged();
}

void MapView::viewChanged()
{
    m_dirty = true;
    update();
    updateReadout();
}

MapReadout MapView::readoutAt(const QPointF &pos) const { return m_model->readoutAt(m_viewport->toWorld(pos)); }

QString MapView::readoutText(const MapReadout &r) const
{
    const QLocale l;
    const QString at = tr("x %1 m, y %2 m").arg(l.toString(r.x, 'f', 2), l.toString(r.y, 'f', 2));
    if (!r.valid)
        return tr("%1: outside the map").arg(at);
    if (!r.observed)
        return tr("%1: not scanned").arg(at);
    QString text = tr("%1: p(O) %2").arg(at, l.toString(r.occupancy, 'f', 3));
    if (r.hasPMin)
        text += tr(", p_min %1").arg(l.toString(r.pMin, 'f', 3));
    if (r.hasNormal)
        text += tr(", normal %1 deg").arg(l.toString(r.normalDeg, 'f', 0));
    text += tr(", scanned from %1 of %2 directions").arg(r.scanned).arg(r.directionBins);
    return text;
}

void MapView::updateReadout()
{
    if (m_mouse.x() < 0)
        return;
    emit readoutChanged(readoutText(readoutAt(m_mouse)));
}

bool MapView::exportViewPng(const QString &path, QString *error)
{
    refreshWithin({}); // every changed tile, not a refresh's share
    const QImage img = grab().toImage();
    if (img.save(path, "PNG"))
        return true;
    if (error)
        *error = tr("%1: cannot write the PNG file").arg(path);
    return false;
}

bool MapView::exportRosMap(const QString &prefix, QString *error) const
{
    std::string e;
    if (m_model->source() && mapping::writeRosMap(m_model->source()->whole(), prefix.toStdString(), e))
        return true;
    if (error)
        *error = m_model->source() ? QString::fromStdString(e) : tr("there is no map to export");
    return false;
}

bool MapView::exportColourPng(const QString &path, QString *error) const
{
    std::string e;
    mapping::ImageOptions o;
    o.normals = m_model->isLayerVisible(MapLayer::Normals);
    o.trajectory = m_model->isLayerVisible(MapLayer::Trajectory);
    if (m_model->source() && mapping::writeImage(m_model->source()->whole(), path.toStdString(), o, e))
        return true;
    if (error)
        *error = m_model->source() ? QString::fromStdString(e) : tr("there is no map to export");
    return false;
}

void MapView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    MapPainter(p, *m_model, *m_viewport).paint();
    if (!m_model->hasMap()) {
        p.setPen(Qt::white);
        p.drawText(rect(), Qt::AlignCenter, tr("No map yet: start a drive, replay a recording or connect to a robot"));
    }
    ++m_paints;
    m_dirty = false;
}

void MapView::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    m_viewport->setSize(size());
    if (!m_fitted || !m_model->hasMap() || (!m_userView && !m_follow))
        fitToMap();
    m_dirty = true;
}

void MapView::mouseMoveEvent(QMouseEvent *event)
{
    m_mouse = event->position();
    if (m_dragging) {
        m_viewport->panBy(m_mouse - m_dragLast);
        m_dragLast = m_mouse;
        m_userView = true;
        setFollowRobot(false); // the user took over
        viewChanged();
        return;
    }
    updateReadout();
}

MapLegend::Layout MapView::legendLayout() const
{
    return MapPainter::legendLayout(*m_model, *m_viewport, font());
}

void MapView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return QWidget::mousePressEvent(event);
    const MapLegend::Layout legend = legendLayout();
    if (legend.button.contains(event->position())) {
        m_model->setLegendMode(MapLegend::toggled(legend.open));
        m_dirty = true;
        update();
        return;
    }
    m_dragging = true;
    m_dragLast = event->position();
    setCursor(Qt::ClosedHandCursor);
}

void MapView::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton) {
        m_dragging = false;
        unsetCursor();
    }
}

void MapView::mouseDoubleClickEvent(QMouseEvent *event)
{
    // A quick second click on the legend's button is a click on it, not "follow the robot".
    if (legendLayout().button.contains(event->position()))
        return mousePressEvent(event);
    setFollowRobot(!m_follow);
}

void MapView::wheelEvent(QWheelEvent *event)
{
    const double units = event->angleDelta().y();
    if (units == 0)
        return;
    m_mouse = event->position();
    // Following the robot keeps it centred, so zoom around the centre then.
    const QPointF at = m_follow ? QPointF(width() / 2.0, height() / 2.0) : m_mouse;
    m_viewport->zoomAt(at, std::pow(kWheelStep, units));
    m_userView = true;
    viewChanged();
    event->accept();
}

void MapView::keyPressEvent(QKeyEvent *event)
{
    const QPointF centre(width() / 2.0, height() / 2.0);
    switch (event->key()) {
    case Qt::Key_F: fitToMap(); break;
    case Qt::Key_Plus: case Qt::Key_Equal: m_viewport->zoomAt(centre, 1.25); m_userView = true; viewChanged(); break;
    case Qt::Key_Minus: m_viewport->zoomAt(centre, 0.8); m_userView = true; viewChanged(); break;
    case Qt::Key_R: setFollowRobot(!m_follow); break;
    default: QWidget::keyPressEvent(event);
    }
}

void MapView::leaveEvent(QEvent *)
{
    m_mouse = {-1, -1};
    emit readoutChanged(QString());
}

} // namespace radar::widgets
