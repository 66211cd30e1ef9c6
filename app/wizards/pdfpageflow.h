#pragma once
// Lays a report down the pages of a QPdfWriter: headings kept with what follows them, wrapped
// text, monospaced lines that break anywhere (a JSON text has no spaces to break at), a two-
// column table whose rows continue on the next page, and pictures kept with their caption.
// Every page ends with the report's title and its page number.

#include <QFont>
#include <QPixmap>
#include <QString>
#include <QStringList>

#include <utility>
#include <vector>

class QPainter;
class QPdfWriter;

namespace radar::wizards {

class PdfPageFlow {
public:
    PdfPageFlow(QPdfWriter &writer, QPainter &painter, const QString &footer);

    void heading(const QString &text, int pointSize);
    void text(const QString &text, int pointSize);
    // A heading and lines under it in a fixed-pitch font, one each (a line wider than the page
    // wraps at any character), kept on one page when they fit on one.
    void code(const QString &title, const QStringList &lines, int pointSize);
    void table(const QString &first, const QString &second, const std::vector<std::pair<QString, QString>> &rows, int pointSize);
    // The same with any number of columns: the first takes two fifths of the width, the others
    // share the rest (thesis Table 6.1's material, transmittance, reflectivity).
    void grid(const QStringList &header, const std::vector<QStringList> &rows, int pointSize);
    void figure(const QString &caption, const QPixmap &picture);
    // The last page's footer.
    void finish();
    int page() const { return m_page; }   // the page being written, from 1
    int y() const { return m_y; }         // where the next item starts on it

private:
    int heightOf(const QString &text, const QFont &font, int width, int flags) const;
    void room(int height);
    void newPage();
    void footer();
    QFont font(int pointSize, bool bold = false, bool fixed = false) const;

    QPdfWriter &m_writer;
    QPainter &m_p;
    QString m_footer;
    QFont m_base;                  // the painter's font at the start: the footer's and the text's
    int m_width = 0, m_height = 0, m_y = 0, m_page = 1;
    int m_footerHeight = 0;
};

} // namespace radar::wizards
