#include "mapparamsdialog.h"

#include "jsonparse.h"

#include <nlohmann/json.hpp>

#include <QDialogButtonBox>
#include <QFontDatabase>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace radar::workbench {

MapParamsDialog::MapParamsDialog(const mapping::MappingParams &params, QWidget *parent)
    : QDialog(parent)
    , m_params(params)
{
    setWindowTitle(tr("Mapping parameters"));
    auto *layout = new QVBoxLayout(this);
    auto *help = new QLabel(tr("The mapping engine's parameters (docs/mapping.md). Defaults are the thesis' values; "
                               "the range limits follow the radar's configuration unless given here."),
                            this);
    help->setWordWrap(true);
    layout->addWidget(help);
    m_text = new QPlainTextEdit(this);
    m_text->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    m_text->setPlainText(QString::fromStdString(mapping::paramsToJson(params).dump(2)));
    layout->addWidget(m_text, 1);
    m_error = new QLabel(this);
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #b00000;"));
    m_error->hide();
    layout->addWidget(m_error);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &MapParamsDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this, [this] {
        m_text->setPlainText(QString::fromStdString(mapping::paramsToJson(mapping::MappingParams{}).dump(2)));
    });
    layout->addWidget(buttons);
    resize(520, 560);
}

bool MapParamsDialog::parse(const QString &text, mapping::MappingParams &out, QString &error)
{
    nlohmann::json json;
    std::string why;
    if (!parseJson(text.toStdString(), json, why, {.root = "parameters"})) {
        error = QString::fromStdString(why);
        return false;
    }
    mapping::MappingParams p;
    if (!mapping::paramsFromJson(json, p, why)) {
        error = QString::fromStdString(why);
        return false;
    }
    why = mapping::validate(p);
    if (!why.empty()) {
        error = QString::fromStdString(why);
        return false;
    }
    out = p;
    return true;
}

void MapParamsDialog::accept()
{
    QString error;
    if (!parse(m_text->toPlainText(), m_params, error)) {
        m_error->setText(tr("Not accepted: %1").arg(error));
        m_error->show();
        return;
    }
    QDialog::accept();
}

} // namespace radar::workbench
