// The "Fisheye Lens" action, shared by the toolbar and the Filters-menu action groups.
#include "pqFisheyeLensMenuActions.h"
#include "pqFisheyeLensToolBarActions.h"

#include "pqCoreUtilities.h"
#include "pqFisheyeLensReaction.h"
#include "pqProxyGroupMenuManager.h"

#include <QAction>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>

namespace
{
QAction* AddFisheyeLensAction(QActionGroup* group)
{
  QAction* action = new QAction(QObject::tr("Fisheye Lens"), group);
  action->setObjectName("actionFisheyeLens");
  action->setToolTip(QObject::tr(
    "Look at the selected image's slice through an interactive fish-eye lens (O: lens on/off, "
    "+/-: radius, Ctrl +/-: magnification)"));
  action->setStatusTip(action->toolTip());
  new pqFisheyeLensReaction(action);
  return action;
}

// ParaView's Filters menu, nullptr without a main window.
QMenu* FiltersMenu()
{
  QMainWindow* window = qobject_cast<QMainWindow*>(pqCoreUtilities::mainWidget());
  if (!window)
  {
    return nullptr;
  }
  for (QAction* entry : window->menuBar()->actions())
  {
    if (entry->menu() && entry->text().remove('&') == "Filters")
    {
      return entry->menu();
    }
  }
  return nullptr;
}
}

pqFisheyeLensToolBarActions::pqFisheyeLensToolBarActions(QObject* parent)
  : QActionGroup(parent)
{
  AddFisheyeLensAction(this);
}

pqFisheyeLensMenuActions::pqFisheyeLensMenuActions(QObject* parent)
  : QActionGroup(parent)
{
  QAction* action = AddFisheyeLensAction(this);
  // ParaView puts the group's actions into the Filters menu once, but the Filters menu's
  // manager clears and rebuilds that menu whenever filter definitions change (a plugin load
  // does that): append the action again after every rebuild.
  QMenu* menu = FiltersMenu();
  pqProxyGroupMenuManager* manager = menu
    ? menu->findChild<pqProxyGroupMenuManager*>(QString(), Qt::FindDirectChildrenOnly)
    : nullptr;
  if (manager)
  {
    QObject::connect(manager, &pqProxyGroupMenuManager::menuPopulated, action,
      [menu, action]()
      {
        menu->addSeparator();
        menu->addAction(action);
      });
  }
}
