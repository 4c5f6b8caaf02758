// The "Fisheye Lens" action, shared by the toolbar and the Filters-menu action groups.
#include "pqFisheyeLensMenuActions.h"
#include "pqFisheyeLensToolBarActions.h"

#include "pqFisheyeLensReaction.h"

#include <QAction>

namespace
{
void AddFisheyeLensAction(QActionGroup* group)
{
  QAction* action = new QAction(QObject::tr("Fisheye Lens"), group);
  action->setObjectName("actionFisheyeLens");
  action->setToolTip(QObject::tr(
    "Look at the selected image's slice through an interactive fish-eye lens (O: lens on/off, "
    "+/-: radius, Ctrl +/-: magnification)"));
  action->setStatusTip(action->toolTip());
  new pqFisheyeLensReaction(action);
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
  AddFisheyeLensAction(this);
}
