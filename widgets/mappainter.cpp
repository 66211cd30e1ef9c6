#include "mappainter.h"

#include "mapcolors.h"
#include "mapviewmodel.h"
#include "mapviewport.h"

#include <QLocale>
#include <QPainterPath>

#include <cmath>
#include <numbers>

namespace radar::widgets {

namespace {

const QColor kBackground(96, 96, 96);
const QColor kTrail(30, 80, 220);      // the PNG's trajectory blue
const QColor kNormal(220, 30, 30);     // the PNG's normals red
const QColor kTarget(235, 120, 0);
const QColor kRobot(20, 140, 60);
constexpr double kDeg = std::numbers::pi / 180.0;

QPointF toScreen(const MapViewport &v, double x, double y) { return v.toScreen(QPointF(x, y)); }

} // namespace

MapPainter::MapPainter(QPainter &painter, const MapViewModel &model, const MapViewport &viewport)
    : m_p(painter), m_model(model), m_view(viewport)
{
}

double MapPainter::niceStep(double pixelsPerMetre, double minPx)
{
    const double raw = minPx / std::max(1e-9, pixelsPerMetre);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (double f : {1.0, 2.0, 5.0, 10.0})
        if (f * mag >= raw)
            return f * mag;
    return 10 * mag;
}

QString MapPainter::lengthText(double m)
{
    const QLocale l;
    if (m < 1)
        return tr("%1 cm").arg(l.toString(m * 100, 'g', 3));
    if (m < 1000)
        return tr("%1 m").arg(l.toString(m, 'g', 4));
    return tr("%1 km").arg(l.toString(m / 1000, 'g', 4));
}

int MapPainter::normalStep(double pixelsPerCell)
{
    if (pixelsPerCell < 2.5)
        return 0;
    return std::max(1, static_cast<int>(std::ceil(16.0 / pixelsPerCell)));
}

void MapPainter::paint()
{
    m_p.fillRect(QRectF(QPointF(0, 0), m_view.size()), kBackground);
    paintRaster();
    if (m_model.isLayerVisible(MapLayer::Grid))
        paintGrid();
    if (m_model.isLayerVisible(MapLayer::Normals) && m_model.layerAvailable(MapLayer::Normals))
        paintNormals();
    if (m_model.isLayerVisible(MapLayer::Trajectory))
        paintTrail();
    if (m_model.isLayerVisible(MapLayer::Robot))
        paintRobot();
    if (m_model.isLayerVisible(MapLayer::Targets))
        paintTargets();
    paintScaleBar();
    paintLegend();
}

void MapPainter::paintRaster()
{
    const MapTileCache &t = m_model.tiles();
    if (t.empty())
        return;
    // Only the visible part of the images, nearest neighbour: cells stay crisp when zoomed in.
    const QRectF map = t.worldRect(), vis = m_view.visibleWorld().intersected(map);
    if (vis.isEmpty())
        return;
    const double res = t.resolution();
    const QRectF src((vis.left() - map.left()) / res, (map.bottom() - vis.bottom()) / res, vis.width() / res,
                     vis.height() / res);
    const QRectF dst = m_view.toScreen(vis);
    m_p.setRenderHint(QPainter::SmoothPixmapTransform, false);
    if (m_model.isLayerVisible(MapLayer::Occupancy))
        m_p.drawImage(dst, t.occupancy(), src);
    else
        m_p.fillRect(dst, QColor(MapColors::kUnknown));
    if (m_model.isLayerVisible(MapLayer::Scanned))
        m_p.drawImage(dst, t.scanned(), src);
    if (m_model.isLayerVisible(MapLayer::PMin) && t.hasPMin())
        m_p.drawImage(dst, t.pMin(), src);
}

void MapPainter::paintGrid()
{
    const double step = niceStep(m_view.scale(), 60);
    const QRectF vis = m_view.visibleWorld();
    m_p.setPen(QPen(QColor(70, 110, 160, 90), 0));
    for (double x = std::ceil(vis.left() / step) * step; x <= vis.right(); x += step) {
        const double sx = toScreen(m_view, x, 0).x();
        m_p.drawLine(QPointF(sx, 0), QPointF(sx, m_view.size().height()));
    }
    for (double y = std::ceil(vis.top() / step) * step; y <= vis.bottom(); y += step) {
        const double sy = toScreen(m_view, 0, y).y();
        m_p.drawLine(QPointF(0, sy), QPointF(m_view.size().width(), sy));
    }
}

void MapPainter::paintNormals()
{
    const double cellPx = m_model.tiles().resolution() * m_view.scale();
    const int step = normalStep(cellPx);
    if (step == 0)
        return;
    const double lengthM = 12.0 / m_view.scale();
    m_p.setRenderHint(QPainter::Antialiasing, true);
    m_p.setPen(QPen(kNormal, 1.5));
    for (const QLineF &a : m_model.normalArrows(m_view.visibleWorld(), step, lengthM)) {
        const QLineF s(m_view.toScreen(a.p1()), m_view.toScreen(a.p2()));
        m_p.drawLine(s);
        QLineF head(s.p2(), s.p1());
        head.setLength(4);
        for (double turn : {-30.0, 30.0}) {
            QLineF h = head;
            h.setAngle(head.angle() + turn);
            m_p.drawLine(h);
        }
    }
}

void MapPainter::paintTrail()
{
    const auto &trail = m_model.trail();
    if (trail.size() < 2)
        return;
    QPolygonF line;
    line.reserve(static_cast<qsizetype>(trail.size()));
    QPointF last(-1e9, -1e9);
    for (const QPointF &w : trail) {
        const QPointF s = m_view.toScreen(w);
        // Points within two pixels of the last add nothing to see.
        if (std::abs(s.x() - last.x()) + std::abs(s.y() - last.y()) >= 2.0 || &w == &trail.back()) {
            line << s;
            last = s;
        }
    }
    // Aliased: an antialiased wide polyline of thousands of points costs a frame's budget.
    m_p.setRenderHint(QPainter::Antialiasing, false);
    m_p.setPen(QPen(kTrail, 2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    m_p.drawPolyline(line);
}

void MapPainter::paintTargets()
{
    m_p.setRenderHint(QPainter::Antialiasing, true);
    m_p.setPen(QPen(Qt::black, 1));
    m_p.setBrush(kTarget);
    for (const QPointF &w : m_model.targetPoints())
        m_p.drawEllipse(m_view.toScreen(w), 4, 4);
}

void MapPainter::paintRobot()
{
    const MapRobot r = m_model.robot();
    if (!r.valid)
        return;
    const QPointF at = toScreen(m_view, r.x, r.y);
    m_p.setRenderHint(QPainter::Antialiasing, true);
    // The cone: a sector of the beam width out to the range limit (screen angles turn the other way).
    const double radius = r.rangeM * m_view.scale();
    QPainterPath cone;
    cone.moveTo(at);
    cone.arcTo(QRectF(at.x() - radius, at.y() - radius, 2 * radius, 2 * radius), r.beamHeadingDeg - r.beamWidthDeg / 2,
               r.beamWidthDeg);
    cone.closeSubpath();
    m_p.setPen(QPen(QColor(20, 140, 60, 200), 1));
    m_p.setBrush(QColor(60, 200, 90, 50));
    m_p.drawPath(cone);
    // The robot: a triangle pointing along its heading, at least 14 px long.
    const double len = std::max(14.0, 0.4 * m_view.scale()), c = std::cos(r.headingDeg * kDeg), s = std::sin(r.headingDeg * kDeg);
    auto body = [&](double f, double l) { return QPointF(at.x() + f * c * len - l * s * len, at.y() - f * s * len - l * c * len); };
    const QPolygonF tri{body(0.6, 0), body(-0.4, 0.35), body(-0.4, -0.35)};
    m_p.setPen(QPen(Qt::black, 1));
    m_p.setBrush(kRobot);
    m_p.drawPolygon(tri);
}

void MapPainter::paintScaleBar()
{
    const double step = niceStep(m_view.scale(), 80);
    const double px = step * m_view.scale();
    const QPointF a(14, m_view.size().height() - 16), b(14 + px, a.y());
    const QString text = lengthText(step);
    const QFontMetrics fm(m_p.font());
    m_p.setRenderHint(QPainter::Antialiasing, false);
    m_p.fillRect(QRectF(a.x() - 6, a.y() - fm.height() - 8, px + 12, fm.height() + 16), QColor(255, 255, 255, 200));
    m_p.setPen(QPen(Qt::black, 2));
    m_p.drawLine(a, b);
    m_p.drawLine(a, a - QPointF(0, 5));
    m_p.drawLine(b, b - QPointF(0, 5));
    m_p.drawText(QRectF(a.x(), a.y() - fm.height() - 6, px, fm.height()), Qt::AlignCenter, text);
}

std::vector<MapPainter::LegendRow> MapPainter::legendRows(const MapViewModel &model, const MapViewport &view)
{
    std::vector<LegendRow> rows;
    const int bins = model.tiles().directionBins();
    const bool arrows = normalStep(model.tiles().resolution() * view.scale()) > 0;
    for (MapLayer l : kAllMapLayers) {
        if (!model.isLayerVisible(l) || !model.layerAvailable(l))
            continue;
        switch (l) {
        case MapLayer::Occupancy: rows.push_back({l, tr("free - occupied, grey unknown")}); break;
        case MapLayer::PMin: rows.push_back({l, tr("p_min 0 - %1").arg(QLocale().toString(MapColors::kPMinTop))}); break;
        case MapLayer::Scanned: rows.push_back({l, tr("scanned directions 1 - %1").arg(bins)}); break;
        case MapLayer::Normals: rows.push_back({l, arrows ? tr("normals") : tr("normals (zoom in)")}); break;
        case MapLayer::Trajectory: rows.push_back({l, tr("trajectory")}); break;
        case MapLayer::Robot: rows.push_back({l, tr("robot and sensor cone")}); break;
        case MapLayer::Targets: rows.push_back({l, tr("targets of the last frame")}); break;
        case MapLayer::Grid: rows.push_back({l, tr("grid %1").arg(lengthText(niceStep(view.scale(), 60)))}); break;
        }
    }
    return rows;
}

MapLegend::Layout MapPainter::legendLayout(const MapViewModel &model, const MapViewport &view, const QFont &viewFont)
{
    std::vector<QString> texts;
    for (const LegendRow &r : legendRows(model, view))
        texts.push_back(r.text);
    return MapLegend::layout(texts, view.size(), MapLegend::font(viewFont), model.legendMode());
}

void MapPainter::paintLegend()
{
    const std::vector<LegendRow> rows = legendRows(m_model, m_view);
    if (rows.empty())
        return;
    const MapColors &lut = MapColors::instance();
    const QFont viewFont = m_p.font();
    const MapLegend::Layout l = legendLayout(m_model, m_view, viewFont);
    m_p.setFont(MapLegend::font(viewFont));
    m_p.setRenderHint(QPainter::Antialiasing, false);
    m_p.setPen(QPen(QColor(0, 0, 0, 120), 1));
    m_p.setBrush(QColor(255, 255, 255, 215));
    m_p.drawRect(l.box);
    m_p.setPen(Qt::black);
    m_p.drawText(l.button.adjusted(l.pad, 0, -l.pad, 0), Qt::AlignVCenter | Qt::AlignLeft, MapLegend::title(l.open));
    if (!l.open) {
        m_p.setFont(viewFont);
        return;
    }
    const double pad = l.pad, swatch = l.swatch, row = l.rowHeight, textW = l.textWidth;
    const QRectF box = l.box;
    double y = l.firstRowTop;
    for (const LegendRow &e : rows) {
        const QRectF sw(box.left() + pad, y + 3, swatch, row - 6);
        auto ramp = [&](auto colourAt) {
            for (int i = 0; i < swatch; ++i)
                m_p.fillRect(QRectF(sw.left() + i, sw.top(), 1, sw.height()), QColor::fromRgba(colourAt(i / double(swatch - 1))));
        };
        m_p.setRenderHint(QPainter::Antialiasing, true);
        const QPointF mid(sw.left(), sw.center().y());
        switch (e.layer) {
        case MapLayer::Occupancy:
            ramp([&](double t) { return lut.occupancy(static_cast<float>(0.02 + 0.96 * t), true); });
            m_p.fillRect(QRectF(sw.right() - 8, sw.top(), 8, sw.height()), QColor(MapColors::kUnknown));
            break;
        case MapLayer::PMin: ramp([&](double t) { return lut.pMinLegend(t); }); break;
        case MapLayer::Scanned: ramp([&](double t) { return lut.scannedLegend(t); }); break;
        case MapLayer::Normals:
            m_p.setPen(QPen(kNormal, 1.5));
            m_p.drawLine(mid + QPointF(8, 0), mid + QPointF(swatch - 8, 0));
            m_p.drawLine(mid + QPointF(swatch - 8, 0), mid + QPointF(swatch - 12, -3));
            m_p.drawLine(mid + QPointF(swatch - 8, 0), mid + QPointF(swatch - 12, 3));
            break;
        case MapLayer::Trajectory:
            m_p.setPen(QPen(kTrail, 2));
            m_p.drawLine(mid + QPointF(4, 0), mid + QPointF(swatch - 4, 0));
            break;
        case MapLayer::Robot: {
            m_p.setPen(QPen(QColor(20, 140, 60, 200), 1));
            m_p.setBrush(QColor(60, 200, 90, 80));
            m_p.drawPolygon(QPolygonF{mid + QPointF(10, 0), mid + QPointF(swatch - 4, -sw.height() / 2),
                                      mid + QPointF(swatch - 4, sw.height() / 2)});
            m_p.setPen(QPen(Qt::black, 1));
            m_p.setBrush(kRobot);
            m_p.drawPolygon(QPolygonF{mid + QPointF(14, 0), mid + QPointF(4, -5), mid + QPointF(4, 5)});
            break;
        }
        case MapLayer::Targets:
            m_p.setPen(QPen(Qt::black, 1));
            m_p.setBrush(kTarget);
            m_p.drawEllipse(sw.center(), 4, 4);
            break;
        case MapLayer::Grid:
            m_p.setPen(QPen(QColor(70, 110, 160, 160), 1));
            for (double gx : {0.25, 0.5, 0.75})
                m_p.drawLine(QPointF(sw.left() + gx * swatch, sw.top()), QPointF(sw.left() + gx * swatch, sw.bottom()));
            break;
        }
        m_p.setPen(Qt::black);
        m_p.drawText(QRectF(sw.right() + pad, y, textW + 2, row), Qt::AlignVCenter | Qt::AlignLeft, e.text);
        y += row;
    }
    m_p.setFont(viewFont);
}

} // namespace radar::widgets
