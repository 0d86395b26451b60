#include "workbench/ViewUpdateQueue.h"

#include <QTabWidget>

#include <algorithm>

namespace rotortwin::workbench
{

ViewUpdateQueue::ViewUpdateQueue(QTabWidget* tabs, QObject* parent)
  : QObject(parent)
  , m_tabs(tabs)
{
  m_idle.setSingleShot(true);
  connect(&m_idle, &QTimer::timeout, this, &ViewUpdateQueue::applyNext);
  connect(m_tabs, &QTabWidget::currentChanged, this, [this] { flush(m_tabs->currentWidget()); });
}

bool ViewUpdateQueue::isOnScreen(QWidget* view) const
{
  return m_tabs->indexOf(view) < 0 || m_tabs->currentWidget() == view;
}

void ViewUpdateQueue::post(QWidget* view, std::function<void()> update)
{
  auto it = std::find_if(
    m_pending.begin(), m_pending.end(), [view](const Pending& p) { return p.view == view; });
  if (isOnScreen(view))
  {
    if (it != m_pending.end())
      m_pending.erase(it);
    update();
    return;
  }
  if (it != m_pending.end())
    it->update = std::move(update);
  else
    m_pending.push_back({ view, std::move(update) });
  m_idle.start(kHiddenDelayMs);
}

void ViewUpdateQueue::flush(QWidget* view)
{
  // Taken out of the list before it runs: an update may post again.
  for (std::size_t i = 0; i < m_pending.size();)
  {
    if (view && m_pending[i].view != view)
    {
      ++i;
      continue;
    }
    auto update = std::move(m_pending[i].update);
    m_pending.erase(m_pending.begin() + static_cast<std::ptrdiff_t>(i));
    update();
    if (view)
      return;
    i = 0;
  }
}

bool ViewUpdateQueue::isPending(QWidget* view) const
{
  return std::any_of(m_pending.begin(),
                     m_pending.end(),
                     [view](const Pending& p) { return !view || p.view == view; });
}

void ViewUpdateQueue::applyNext()
{
  if (m_pending.empty())
    return;
  auto update = std::move(m_pending.front().update);
  m_pending.erase(m_pending.begin());
  update();
  if (!m_pending.empty())
    m_idle.start(0);
}

} // namespace rotortwin::workbench
