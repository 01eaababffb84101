#include "editor/diagram/layout_engine.h"

#include "lang/sync_graph.h"

#include <algorithm>
#include <cmath>

namespace yalta::editor::diagram {

namespace {

using lang::Node;
using lang::NodeKind;

// Sizes in scene units (pixels at zoom 1).
constexpr double kPad = 10;
constexpr double kIcon = 24;
constexpr double kActMinWidth = 150;
constexpr double kActHeight = 52;
constexpr double kReactMinWidth = 120;
constexpr double kReactHeight = 36;
constexpr double kNothingWidth = 64;
constexpr double kNothingHeight = 22;
constexpr double kEmptyWidth = 40;
constexpr double kEmptyHeight = 16;
constexpr double kSeqGap = 26;    // room for the arrow between two instructions
constexpr double kBranchGap = 28; // between two branches side by side
constexpr double kCaption = 16;   // height of a caption line
constexpr double kBar = 6;        // par fork and join bars
constexpr double kBarOverhang = 14;
constexpr double kBarGap = 20; // bar to branch
constexpr double kMarker = 20; // cond diamond, alt choice mark
constexpr double kFanGap = 12;
constexpr double kTqHeader = 26;
constexpr double kLoopLane = 24;

double snap(double value) {
    return std::ceil(value);
}

// Where a sync link leaves a and enters b: the facing sides when the boxes stand side
// by side, else their bottom and top.
std::pair<QPointF, QPointF> facingSides(const QRectF &a, const QRectF &b) {
    if (b.left() >= a.right())
        return {QPointF(a.right(), a.center().y()), QPointF(b.left(), b.center().y())};
    if (b.right() <= a.left())
        return {QPointF(a.left(), a.center().y()), QPointF(b.right(), b.center().y())};
    if (b.top() >= a.bottom())
        return {QPointF(a.center().x(), a.bottom()), QPointF(b.center().x(), b.top())};
    return {QPointF(a.center().x(), a.top()), QPointF(b.center().x(), b.bottom())};
}

// Whether the segment ab passes through r (Liang-Barsky clipping).
bool segmentHits(QPointF a, QPointF b, const QRectF &r) {
    double t0 = 0, t1 = 1;
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {a.x() - r.left(), r.right() - a.x(), a.y() - r.top(), r.bottom() - a.y()};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0) {
            if (q[i] < 0)
                return false;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 > t1)
            return false;
    }
    return true;
}

QPointF cubicAt(const SyncLink &link, double t) {
    const double u = 1 - t;
    return u * u * u * link.from + 3 * u * u * t * link.control1() + 3 * u * t * t * link.control2()
           + t * t * t * link.to;
}

// Whether the link's curve, as a polyline of a few segments, crosses a box of the par
// (other than its two ends).
bool crossesBoxes(const SyncLink &link, const DiagramLayout &layout, int par) {
    constexpr int kSteps = 12;
    const int parDepth = layout.boxes[static_cast<std::size_t>(par)].depth;
    for (std::size_t j = static_cast<std::size_t>(par) + 1;
         j < layout.boxes.size() && layout.boxes[j].depth > parDepth; ++j) {
        const NodeBox &box = layout.boxes[j];
        const bool leaf = box.shape >= BoxShape::Atomic;
        if (!leaf || box.id == link.fromId || box.id == link.toId)
            continue;
        QPointF previous = link.from;
        for (int step = 1; step <= kSteps; ++step) {
            const QPointF next = cubicAt(link, double(step) / kSteps);
            if (segmentHits(previous, next, box.rect.adjusted(-2, -2, 2, 2)))
                return true;
            previous = next;
        }
    }
    return false;
}

std::string iconFor(const lang::ClassDecl *cls, lang::ActType type) {
    if (cls && cls->primitive) {
        const std::string &p = cls->primitive->name.text;
        if (p == "move" || p == "grasp" || p == "release" || p == "track" || p == "wait")
            return p;
        if (p == "align" || p == "insert" || p == "turn")
            return "assemble";
    }
    if (cls && cls->mode == lang::Mode::Manual)
        return "manual";
    switch (type) {
    case lang::ActType::Atom:
        return "atomic";
    case lang::ActType::Cont:
        return "continuous";
    case lang::ActType::Comp:
        return "composite";
    }
    return "atomic";
}

} // namespace

LayoutEngine::LayoutEngine(const TextMeasure &measure)
    : m_measure(measure) {}

DiagramLayout LayoutEngine::layoutPlan(const lang::Program &program) {
    if (!program.plan)
        return {};
    return layoutTerm(program.plan->body, program, nullptr);
}

DiagramLayout LayoutEngine::layoutTerm(const Node &root,
                                       const lang::Program &program,
                                       const lang::ClassDecl *owner) {
    useDeclarations(program, owner);
    m_measured.clear();
    m_boxes.clear();
    measure(root);
    m_boxes.reserve(m_measured.size());
    place(root, 0, QPointF(0, 0), -1, 0);

    DiagramLayout layout;
    layout.bounds = QRectF(QPointF(0, 0), m_measured.front().size);
    layout.boxes = std::move(m_boxes);
    m_drawn = layout.boxes.size();
    layout.index();
    addSyncLinks(root, layout);
    addLinkBounds(layout);
    m_measured.clear();
    m_boxes.clear();
    return layout;
}

// First declaration wins, as in Program's finders; a class's local instances hide the
// plan's.
void LayoutEngine::useDeclarations(const lang::Program &program, const lang::ClassDecl *owner) {
    m_program = &program;
    m_owner = owner;
    m_actions.clear();
    m_classes.clear();
    if (owner)
        for (const lang::ActionDecl &local : owner->actions)
            m_actions.emplace(local.name.text, &local);
    for (const lang::ActionDecl &action : program.actions)
        m_actions.emplace(action.name.text, &action);
    for (const lang::ClassDecl &cls : program.classes)
        m_classes.emplace(cls.name.text, &cls);
}

// A link that arches over boxes may leave the term's rect.
void LayoutEngine::addLinkBounds(DiagramLayout &layout) {
    for (const SyncLink &link : layout.syncs)
        for (const QPointF &point : {link.control1(), link.control2()})
            layout.bounds |= QRectF(point, QSizeF(1, 1));
}

double LayoutEngine::textWidth(const std::string &text, TextRole role) const {
    return snap(m_measure.width(text, role));
}

std::vector<int> LayoutEngine::childIndices(const Node &node, int index) const {
    std::vector<int> indices;
    indices.reserve(node.children.size());
    int next = index + 1;
    for (std::size_t i = 0; i < node.children.size(); ++i) {
        indices.push_back(next);
        next += m_measured[static_cast<std::size_t>(next)].count;
    }
    return indices;
}

std::string LayoutEngine::constructCaption(const Node &node) const {
    switch (node.kind) {
    case NodeKind::Par:
        return node.name.text == "none" ? "par" : "par " + node.name.text;
    case NodeKind::Cond:
        return "cond";
    case NodeKind::Alt:
        return "alt " + node.name.text + ": operator's choice";
    case NodeKind::Tq:
        return "tq";
    default:
        return {};
    }
}

std::string LayoutEngine::branchCaption(const Node &choice, std::size_t branch) const {
    if (choice.kind == NodeKind::Alt)
        return std::to_string(branch + 1);
    if (branch >= choice.guards.size())
        return "?";
    const lang::Guard &guard = choice.guards[branch];
    return guard.isOtherwise() ? "otherwise" : guard.condition.text;
}

void LayoutEngine::describeAction(const Node &act, NodeBox &box) const {
    const auto action = m_actions.find(act.name.text);
    const lang::ActionDecl *decl = action == m_actions.end() ? nullptr : action->second;
    const lang::ClassDecl *cls = nullptr;
    if (decl) {
        const auto found = m_classes.find(decl->className.text);
        cls = found == m_classes.end() ? nullptr : found->second;
    }
    box.title = act.name.text;
    box.subtitle = decl ? decl->className.text : "?";
    box.icon = iconFor(cls, act.actType);
}

int LayoutEngine::measure(const Node &node) {
    const int index = static_cast<int>(m_measured.size());
    m_measured.emplace_back();
    for (const Node &child : node.children)
        measure(child);
    const QSizeF size = sizeOf(node, childSizes(node, index));
    Measured &self = m_measured[static_cast<std::size_t>(index)];
    self.size = size;
    self.count = static_cast<int>(m_measured.size()) - index;
    return index;
}

std::vector<QSizeF> LayoutEngine::childSizes(const Node &node, int index) const {
    std::vector<QSizeF> sizes;
    sizes.reserve(node.children.size());
    for (int child : childIndices(node, index))
        sizes.push_back(m_measured[static_cast<std::size_t>(child)].size);
    return sizes;
}

// One node's size from its children's: all a node's size depends on, so that an edit
// can size the changed node's ancestors from their other children's earlier sizes.
QSizeF LayoutEngine::sizeOf(const Node &node, const std::vector<QSizeF> &children) const {
    auto childSize = [&](std::size_t i) { return children[i]; };
    QSizeF size;
    switch (node.kind) {
    case NodeKind::Seq: {
        double width = 0, height = 0;
        for (std::size_t i = 0; i < children.size(); ++i) {
            width = std::max(width, childSize(i).width());
            height += childSize(i).height() + (i ? kSeqGap : 0);
        }
        size = children.empty() ? QSizeF(kEmptyWidth, kEmptyHeight) : QSizeF(width, height);
        break;
    }
    case NodeKind::Par: {
        double width = 0, height = 0;
        for (std::size_t i = 0; i < children.size(); ++i) {
            width += childSize(i).width() + (i ? kBranchGap : 0);
            height = std::max(height, childSize(i).height());
        }
        width = std::max(width + 2 * kBarOverhang,
                         textWidth(constructCaption(node), TextRole::Caption));
        size = QSizeF(width, kCaption + 2 * (kBar + kBarGap) + height);
        break;
    }
    case NodeKind::Cond:
    case NodeKind::Alt:
        size = measureChoice(node, children);
        break;
    case NodeKind::Tq: {
        const QSizeF body = children.empty() ? QSizeF(kEmptyWidth, kEmptyHeight) : childSize(0);
        const double header = textWidth("tq", TextRole::Caption)
                              + textWidth(branchCaption(node, 0), TextRole::Caption) + kPad;
        const double width = std::max(body.width(), header) + 2 * kPad + kLoopLane;
        size = QSizeF(width, kTqHeader + body.height() + kPad + kBar);
        break;
    }
    case NodeKind::Act: {
        NodeBox probe;
        describeAction(node, probe);
        const double text = std::max(textWidth(probe.title, TextRole::Title),
                                     textWidth(probe.subtitle, TextRole::Subtitle));
        size = QSizeF(std::max(kActMinWidth, 3 * kPad + kIcon + text), kActHeight);
        break;
    }
    case NodeKind::React:
        size = QSizeF(
            std::max(kReactMinWidth, 4 * kPad + kIcon + textWidth(node.name.text, TextRole::Title)),
            kReactHeight);
        break;
    case NodeKind::Nothing:
        size = QSizeF(kNothingWidth, kNothingHeight);
        break;
    }
    return QSizeF(snap(size.width()), snap(size.height()));
}

// A cond or an alt: a mark, a fan line, one slot per branch (its caption over it), a
// merge line. A slot is as wide as its branch or its caption, whichever is wider.
QSizeF LayoutEngine::measureChoice(const Node &node, const std::vector<QSizeF> &children) const {
    double slotSpan = 0, height = 0;
    for (std::size_t i = 0; i < children.size(); ++i) {
        const QSizeF branch = children[i];
        const double caption = textWidth(branchCaption(node, i), TextRole::Caption) + kPad;
        slotSpan += std::max(branch.width(), caption) + (i ? kBranchGap : 0);
        height = std::max(height, branch.height());
    }
    const double mark = kMarker + 2 * (kPad + textWidth(constructCaption(node), TextRole::Caption));
    return QSizeF(std::max(slotSpan, mark), kMarker + kCaption + 4 * kFanGap + height + kBar);
}

void LayoutEngine::place(const Node &node, int index, QPointF topLeft, int parent, int depth) {
    const int self = m_base + static_cast<int>(m_boxes.size());
    m_boxes.emplace_back();
    NodeBox &box = m_boxes.back();
    box.id = node.id;
    box.rect = QRectF(topLeft, m_measured[static_cast<std::size_t>(index)].size);
    box.parent = parent;
    box.depth = depth;
    const std::vector<int> children = childIndices(node, index);
    // The box is done before its children are placed: placing them grows m_boxes, which
    // would leave `box` dangling.
    const std::vector<QPointF> tops = placeParts(node, box, childSizes(node, index));
    for (std::size_t i = 0; i < children.size(); ++i)
        place(node.children[i], children[i], tops[i], self, depth + 1);
}

// A node's own drawing (shape, text, bars, marks, captions, the connectors between its
// children) inside box.rect, from its children's sizes; returns where each child goes.
// A pure function of the node, its rect and the sizes: an edit elsewhere that only moves
// the node moves all of it by the same amount.
std::vector<QPointF>
LayoutEngine::placeParts(const Node &node, NodeBox &box, const std::vector<QSizeF> &children) const {
    std::vector<QPointF> tops;
    tops.reserve(children.size());
    auto childSize = [&](std::size_t i) { return children[i]; };
    const QSizeF size = box.rect.size();
    const double left = box.rect.left(), top = box.rect.top();
    const double centre = left + size.width() / 2;

    switch (node.kind) {
    case NodeKind::Seq: {
        box.shape = BoxShape::Seq;
        double y = top;
        for (std::size_t i = 0; i < children.size(); ++i) {
            const QSizeF child = childSize(i);
            if (i)
                box.connectors.push_back(
                    {{QPointF(centre, y - kSeqGap), QPointF(centre, y)}, true});
            tops.push_back(QPointF(centre - child.width() / 2, y));
            y += child.height() + kSeqGap;
        }
        break;
    }
    case NodeKind::Par: {
        box.shape = BoxShape::Par;
        double branches = 0;
        for (std::size_t i = 0; i < children.size(); ++i)
            branches += childSize(i).width() + (i ? kBranchGap : 0);
        const double forkTop = top + kCaption;
        const double branchTop = forkTop + kBar + kBarGap;
        const double joinTop = top + size.height() - kBar;
        double x = centre - branches / 2;
        double firstCentre = centre, lastCentre = centre;
        for (std::size_t i = 0; i < children.size(); ++i) {
            const QSizeF child = childSize(i);
            const double branchCentre = x + child.width() / 2;
            if (i == 0)
                firstCentre = branchCentre;
            lastCentre = branchCentre;
            box.connectors.push_back(
                {{QPointF(branchCentre, forkTop + kBar), QPointF(branchCentre, branchTop)}, true});
            box.connectors.push_back({{QPointF(branchCentre, branchTop + child.height()),
                                       QPointF(branchCentre, joinTop)},
                                      false});
            tops.push_back(QPointF(x, branchTop));
            x += child.width() + kBranchGap;
        }
        const double barLeft = firstCentre - kBarOverhang;
        const double barWidth = lastCentre - firstCentre + 2 * kBarOverhang;
        box.bars = {QRectF(barLeft, forkTop, barWidth, kBar),
                    QRectF(barLeft, joinTop, barWidth, kBar)};
        const std::string caption = constructCaption(node);
        box.captions.push_back(
            {QRectF(std::min(barLeft, left + size.width() - textWidth(caption, TextRole::Caption)),
                    top, textWidth(caption, TextRole::Caption), kCaption),
             caption, CaptionRole::Construct});
        break;
    }
    case NodeKind::Cond:
    case NodeKind::Alt:
        box.shape = node.kind == NodeKind::Cond ? BoxShape::Cond : BoxShape::Alt;
        tops = placeChoice(node, box, children);
        break;
    case NodeKind::Tq: {
        box.shape = BoxShape::Tq;
        const double laneX = left + size.width() - kLoopLane / 2;
        const double innerLeft = left + kPad;
        const double innerWidth = size.width() - 2 * kPad - kLoopLane;
        const double bodyTop = top + kTqHeader;
        const std::string guard = branchCaption(node, 0);
        const double guardWidth = textWidth(guard, TextRole::Caption);
        box.captions.push_back(
            {QRectF(innerLeft, top + 2, textWidth("tq", TextRole::Caption), kCaption), "tq",
             CaptionRole::Construct});
        box.captions.push_back(
            {QRectF(laneX - kPad / 2 - guardWidth, top + 2, guardWidth, kCaption), guard,
             CaptionRole::Guard});
        if (!children.empty()) {
            const QSizeF body = childSize(0);
            const double bodyCentre = innerLeft + innerWidth / 2;
            const double loopY = bodyTop - 5;
            const double belowY = bodyTop + body.height() + kPad / 2;
            box.connectors.push_back(
                {{QPointF(bodyCentre, top), QPointF(bodyCentre, bodyTop)}, true});
            box.connectors.push_back(
                {{QPointF(bodyCentre, bodyTop + body.height()), QPointF(bodyCentre, belowY),
                  QPointF(laneX, belowY), QPointF(laneX, loopY), QPointF(bodyCentre + 4, loopY)},
                 true});
            tops.push_back(QPointF(bodyCentre - body.width() / 2, bodyTop));
        }
        break;
    }
    case NodeKind::Act: {
        switch (node.actType) {
        case lang::ActType::Atom:
            box.shape = BoxShape::Atomic;
            break;
        case lang::ActType::Cont:
            box.shape = BoxShape::Continuous;
            break;
        case lang::ActType::Comp:
            box.shape = BoxShape::Composite;
            break;
        }
        describeAction(node, box);
        break;
    }
    case NodeKind::React:
        box.shape = BoxShape::React;
        box.title = node.name.text;
        box.subtitle = "react";
        box.icon = "event";
        break;
    case NodeKind::Nothing:
        box.shape = BoxShape::Nothing;
        box.title = "nothing";
        break;
    }
    return tops;
}

std::vector<QPointF> LayoutEngine::placeChoice(const Node &node,
                                               NodeBox &box,
                                               const std::vector<QSizeF> &children) const {
    const QRectF rect = box.rect;
    const double centre = rect.center().x();
    std::vector<double> slotWidths;
    double slotSpan = 0;
    for (std::size_t i = 0; i < children.size(); ++i) {
        const QSizeF branch = children[i];
        const double caption = textWidth(branchCaption(node, i), TextRole::Caption) + kPad;
        slotWidths.push_back(std::max(branch.width(), caption));
        slotSpan += slotWidths.back() + (i ? kBranchGap : 0);
    }
    const double fanY = rect.top() + kMarker + kFanGap;
    const double captionTop = fanY + kFanGap / 2;
    const double branchTop = captionTop + kCaption + kFanGap * 1.5;
    const double mergeY = rect.bottom() - kBar;

    box.markers.push_back(QRectF(centre - kMarker / 2, rect.top(), kMarker, kMarker));
    const std::string caption = constructCaption(node);
    box.captions.push_back({QRectF(centre + kMarker / 2 + kPad / 2, rect.top() + 2,
                                   textWidth(caption, TextRole::Caption), kCaption),
                            caption, CaptionRole::Construct});
    box.connectors.push_back(
        {{QPointF(centre, rect.top() + kMarker), QPointF(centre, fanY)}, false});

    std::vector<QPointF> childTops;
    double x = centre - slotSpan / 2;
    double firstCentre = centre, lastCentre = centre;
    for (std::size_t i = 0; i < children.size(); ++i) {
        const QSizeF branch = children[i];
        const double slotCentre = x + slotWidths[i] / 2;
        if (i == 0)
            firstCentre = slotCentre;
        lastCentre = slotCentre;
        const std::string label = branchCaption(node, i);
        const double labelWidth = textWidth(label, TextRole::Caption) + kPad;
        const CaptionRole role =
            node.kind == NodeKind::Alt ? CaptionRole::BranchNumber : CaptionRole::Guard;
        box.captions.push_back(
            {QRectF(slotCentre - labelWidth / 2, captionTop, labelWidth, kCaption), label, role});
        box.connectors.push_back(
            {{QPointF(slotCentre, fanY), QPointF(slotCentre, captionTop)}, false});
        box.connectors.push_back(
            {{QPointF(slotCentre, captionTop + kCaption), QPointF(slotCentre, branchTop)}, true});
        box.connectors.push_back(
            {{QPointF(slotCentre, branchTop + branch.height()), QPointF(slotCentre, mergeY)},
             false});
        childTops.push_back(QPointF(slotCentre - branch.width() / 2, branchTop));
        x += slotWidths[i] + kBranchGap;
    }
    box.connectors.push_back({{QPointF(firstCentre, fanY), QPointF(lastCentre, fanY)}, false});
    box.connectors.push_back({{QPointF(firstCentre, mergeY), QPointF(lastCentre, mergeY)}, false});
    box.connectors.push_back({{QPointF(centre, mergeY), QPointF(centre, rect.bottom())}, false});
    return childTops;
}

// The rules of every par of the term, each between the act nodes it names in that par's
// own graph (lang::SyncGraph: the checker's reading of which action a name means there).
void LayoutEngine::addSyncLinks(const Node &node, DiagramLayout &layout) const {
    addParLinks(node, layout);
    for (const Node &child : node.children)
        addSyncLinks(child, layout);
}

// The links of one node's own rules (a par's): they depend only on the boxes inside it.
void LayoutEngine::addParLinks(const Node &node, DiagramLayout &layout) const {
    if (node.kind != NodeKind::Par)
        return;
    const lang::SyncDecl *rules = lang::syncRulesOf(*m_program, node, m_owner);
    if (!rules)
        return;
    const lang::SyncGraph graph = lang::SyncGraph::build(node, rules);
    for (const lang::SyncRule &rule : rules->rules) {
        const int first = graph.find(rule.first.text);
        const int second = graph.find(rule.second.text);
        if (first < 0 || second < 0)
            continue; // the checker reports it; there is nothing to draw between
        SyncLink link;
        link.kind = rule.kind;
        link.syncName = rules->name.text;
        link.parId = node.id;
        link.fromId = graph.vertex(first).act->id;
        link.toId = graph.vertex(second).act->id;
        const int a = layout.find(link.fromId), b = layout.find(link.toId);
        if (a < 0 || b < 0)
            continue;
        std::tie(link.from, link.to) = facingSides(layout.boxes[static_cast<std::size_t>(a)].rect,
                                                   layout.boxes[static_cast<std::size_t>(b)].rect);
        routeAroundBoxes(link, layout, layout.find(node.id));
        layout.syncs.push_back(std::move(link));
    }
}

// A straight link that would cross another box arches over it (or beside it, for a
// link that runs down): a few growing bends are tried, the first clear one kept.
void LayoutEngine::routeAroundBoxes(SyncLink &link, const DiagramLayout &layout, int par) {
    if (par < 0 || !crossesBoxes(link, layout, par))
        return;
    const bool across =
        std::abs(link.to.x() - link.from.x()) >= std::abs(link.to.y() - link.from.y());
    for (int attempt = 1; attempt <= 6; ++attempt) {
        const double amount = 24.0 * attempt;
        link.bend = across ? QPointF(0, -amount) : QPointF(amount, 0);
        if (!crossesBoxes(link, layout, par))
            return;
    }
}

} // namespace yalta::editor::diagram
