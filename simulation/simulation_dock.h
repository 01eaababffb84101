#pragma once

#include "simulation/simulation_request.h"
#include "util/result.h"

#include <QDockWidget>

class QAction;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QSpinBox;

namespace yalta::editor {
class PlanDocument;
namespace diagram {
class DiagramScene;
}
} // namespace yalta::editor

namespace yalta::simulation {

class ChartScene;
class ChartView;
class SimulationJob;

// The Simulation view (gui.md §4, report §2.1.3): simulates the document's plan as
// `yalta simulate` does (durations min/mid/max, the embedded world or a world file, an
// optional script), or explores its choices within a budget, in a worker thread that
// Cancel stops; then draws the chart (ChartView) and lists the witness or the failures.
// Clicking an action's bar selects its node in the editor's diagram. The document and
// the diagram scene must outlive it.
class SimulationDock : public QDockWidget {
    Q_OBJECT

public:
    SimulationDock(editor::PlanDocument *document,
                   editor::diagram::DiagramScene *diagram,
                   QWidget *parent = nullptr);
    ~SimulationDock() override;

    // Starts a simulation of the document with the view's settings (explore: a search);
    // the error says why it cannot start (it is also shown in the view).
    Status simulate(bool explore);
    void cancel();
    bool isRunning() const;

    SimulationSettings settings() const;
    void setDurations(sim::DurationMode mode);
    void setWorldPath(const QString &path);
    void setScriptPath(const QString &path);
    void setBudget(int budget);

    // Writes the chart to path, SVG or PNG after its suffix; the error says why not.
    bool exportTo(const QString &path, QString *error = nullptr);

    // When the view comes forward (its tab raised, a simulation started) in a main window,
    // its dock is made tall enough for kShownRows rows of the chart (issue 18: beside the
    // diagnostics it showed two); showRows() does it now.
    static constexpr int kShownRows = 8;
    void showRows(int rows = kShownRows);

    ChartScene *chartScene() const { return m_chart; }
    ChartView *chartView() const { return m_view; }
    QListWidget *witnessList() const { return m_witness; }
    QLabel *statusLabel() const { return m_status; }
    QAction *runAction() const { return m_runAction; }
    QAction *exploreAction() const { return m_exploreAction; }
    QAction *cancelAction() const { return m_cancelAction; }

signals:
    // A simulation ended (its chart is shown) or failed to (its error is shown).
    void finished();

private:
    QWidget *createControls();
    void showStatus(const QString &text, bool error);
    void jobFinished();
    void setRunning(bool running);
    void selectAction(const QString &path);
    void browseWorld();
    void browseScript();
    void exportInteractively();

    editor::PlanDocument *m_document;
    editor::diagram::DiagramScene *m_diagram;
    SimulationJob *m_job;
    ChartScene *m_chart;
    ChartView *m_view;
    QListWidget *m_witness;
    QLabel *m_status;
    QComboBox *m_durations = nullptr;
    QLineEdit *m_world = nullptr;
    QLineEdit *m_script = nullptr;
    QSpinBox *m_budget = nullptr;
    QAction *m_runAction;
    QAction *m_exploreAction;
    QAction *m_cancelAction;
    QAction *m_zoomInAction;
    QAction *m_zoomOutAction;
    QAction *m_fitAction;
    QAction *m_exportAction;
    QString m_summary; // how the simulation shown ended
};

} // namespace yalta::simulation
