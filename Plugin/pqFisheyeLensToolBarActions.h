/**
 * @class   pqFisheyeLensToolBarActions
 * @brief   The "Fisheye Lens" action (object name actionFisheyeLens, a pqFisheyeLensReaction)
 *          in ParaView's "Fisheye Lens" toolbar.
 */

#ifndef pqFisheyeLensToolBarActions_h
#define pqFisheyeLensToolBarActions_h

#include <QActionGroup>

class pqFisheyeLensToolBarActions : public QActionGroup
{
  Q_OBJECT

public:
  pqFisheyeLensToolBarActions(QObject* parent);
};

#endif
