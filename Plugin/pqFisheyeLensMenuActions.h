/**
 * @class   pqFisheyeLensMenuActions
 * @brief   The "Fisheye Lens" action (object name actionFisheyeLens, a pqFisheyeLensReaction)
 *          at the end of ParaView's Filters menu.
 *
 * The action is appended again each time ParaView rebuilds the Filters menu.
 */

#ifndef pqFisheyeLensMenuActions_h
#define pqFisheyeLensMenuActions_h

#include <QActionGroup>

class pqFisheyeLensMenuActions : public QActionGroup
{
  Q_OBJECT

public:
  pqFisheyeLensMenuActions(QObject* parent);
};

#endif
