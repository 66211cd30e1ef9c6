#include "checkpage.h"

#include "wizardcontext.h"

#include "spectrumreading.h"

#include "configjson.h"
#include "ifprocessor.h"

#include <QHeaderView>
#include <QPushButton>
#include <QStyle>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace radar::wizards {

namespace {
constexpr int kTargetFrames = 3;
}

CheckPage::CheckPage(WizardContext *context, QWidget *parent) : QWizardPage(parent), m_context(context)
{
    setTitle(tr("Check"));
    setSubTitle(tr("Everything the run needs, and what to do when something is missing"));
    auto *layout = new QVBoxLayout(this);
    m_list = new QTreeWidget;
    m_list->setColumnCount(2);
    m_list->setHeaderLabels({tr("Check"), tr("Result")});
    m_list->setRootIsDecorated(false);
    m_list->setWordWrap(true);
    m_list->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    m_list->header()->setStretchLastSection(true);
    layout->addWidget(m_list);
    m_again = new QPushButton(tr("Check again"));
    connect(m_again, &QPushButton::clicked, this, &CheckPage::runChecks);
    layout->addWidget(m_again, 0, Qt::AlignLeft);
}

void CheckPage::initializePage()
{
    runChecks();
}

bool CheckPage::isComplete() const
{
    return !m_checking && CheckModel::passed(m_items);
}

client::DeviceCall *CheckPage::track(client::DeviceCall *call)
{
    if (m_call)
        m_call->deleteLater();
    m_call = call;
    return call;
}

void CheckPage::runChecks()
{
    ++m_generation;
    m_checking = true;
    CheckInputs &in = m_context->check;
    in = {};
    client::RadarClient *c = m_context->client;
    in.connected = c && c->state() == client::RadarClient::State::Connected;
    in.connectionReason = c ? c->stateReason() : QString();
    show();
    if (!in.connected)
        return finish();
    askLock();
}

void CheckPage::askLock()
{
    const int generation = m_generation;
    // Through the client's own request, so the workbench's lock indicator follows.
    m_context->client->requestLock();
    m_context->client->request(QStringLiteral("SYST:LOCK:REQ?"), true, [this, generation](bool ok, const QByteArray &answer, int code, const QString &error) {
        if (generation != m_generation)
            return;
        if (!ok) {
            m_context->check.devicesError = tr("SYST:LOCK:REQ? failed: %1,\"%2\"").arg(code).arg(error);
            return finish();
        }
        m_context->check.lockHeld = answer.trimmed() == "1";
        show();
        askDevices();
    });
}

void CheckPage::onSuccess(client::DeviceCall *call, QString CheckInputs::*reason, std::function<void(client::DeviceCall *)> next)
{
    track(call);
    connect(call, &client::DeviceCall::finished, this, [this, call, reason, next] {
        if (call != m_call)
            return;
        if (!call->ok()) {
            m_context->check.*reason = call->error();
            return finish();
        }
        next(call);
    });
}

void CheckPage::askDevices()
{
    onSuccess(m_context->devices->presence(), &CheckInputs::devicesError, [this](client::DeviceCall *call) {
        m_context->check.devices = call->info();
        m_context->check.autoHandSteps = m_context->useSimulatorScene && call->info().simulation;
        m_context->instrument->setAutoHandSteps(m_context->check.autoHandSteps);
        show();
        if (m_context->check.autoHandSteps && *m_context->check.lockHeld)
            loadScene();
        else
            askConfig();
    });
}

void CheckPage::loadScene()
{
    onSuccess(m_context->devices->loadScene(m_context->sceneJson()), &CheckInputs::targetError, [this](client::DeviceCall *) { askConfig(); });
}

void CheckPage::askConfig()
{
    onSuccess(m_context->devices->configTexts(-1), &CheckInputs::targetError, [this](client::DeviceCall *call) {
        const auto errors = fromJsonText(call->texts().value(0).toStdString(), RadarConfig{}, m_context->config, "CONF:ALL?");
        if (!errors.empty()) {
            m_context->check.targetError = QString::fromStdString(errors.front().message);
            return finish();
        }
        measureTarget();
    });
}

void CheckPage::measureTarget()
{
    onSuccess(m_context->devices->collect(FrameKind::If, kTargetFrames), &CheckInputs::targetError, [this](client::DeviceCall *call) {
        IfProcessor processor(m_context->config);
        std::vector<Frame> spectra;
        for (const Frame &f : call->frames()) {
            Frame s = f;
            s.kind = FrameKind::Spectrum;
            s.spectrumDb = processor.process(f.ifCodes).db;
            spectra.push_back(std::move(s));
        }
        const std::vector<double> mean = characterization::meanPowerDb(spectra);
        m_context->check.target = CheckModel::findTarget(std::vector<float>(mean.begin(), mean.end()), m_context->config);
        m_context->target = m_context->check.target;
        finish();
    });
}

void CheckPage::finish()
{
    m_checking = false;
    show();
    emit completeChanged();
    emit checksFinished(isComplete());
}

void CheckPage::show()
{
    m_items = CheckModel::evaluate(m_context->kind, m_context->check);
    m_list->clear();
    for (const CheckItem &item : m_items) {
        auto *row = new QTreeWidgetItem({item.title, item.reason});
        const QStyle::StandardPixmap icon = item.status == CheckStatus::Ok        ? QStyle::SP_DialogApplyButton
                                            : item.status == CheckStatus::Warning ? QStyle::SP_MessageBoxWarning
                                            : item.status == CheckStatus::Failed  ? QStyle::SP_MessageBoxCritical
                                                                                  : QStyle::SP_BrowserReload;
        row->setIcon(0, style()->standardIcon(icon));
        row->setToolTip(1, item.reason);
        m_list->addTopLevelItem(row);
    }
    m_again->setEnabled(!m_checking);
}

} // namespace radar::wizards
