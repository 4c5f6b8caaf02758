#include "pqFisheyeLensReadout.h"

#include "vtkCommand.h"
#include "vtkFisheyeSliceFilter.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkSMFisheyeSliceFilterProxy.h"
#include "vtkSMSession.h"

#include <QLabel>
#include <QString>
#include <QTimer>

#include <cmath>
#include <utility>

//-----------------------------------------------------------------------------
pqFisheyeLensReadout::pqFisheyeLensReadout(vtkSMProxy* filter, const std::array<QLabel*, 4>& labels,
  CursorToOutputPoint cursorToOutputPoint, QObject* parent)
  : Superclass(parent)
  , Filter(vtkSMFisheyeSliceFilterProxy::SafeDownCast(filter))
  , CursorToPoint(std::move(cursorToOutputPoint))
{
  for (size_t i = 0; i < labels.size(); ++i)
  {
    this->Labels[i] = labels[i];
  }
  // A probe at once, then at most one per interval (the last position).
  this->Throttle = new QTimer(this);
  this->Throttle->setSingleShot(true);
  this->Throttle->setInterval(Interval());
  QObject::connect(this->Throttle, &QTimer::timeout, this,
    [this]()
    {
      if (this->Pending)
      {
        this->Pending = false;
        this->refresh();
        this->Throttle->start();
      }
    });
  this->show(nullptr);
}

//-----------------------------------------------------------------------------
pqFisheyeLensReadout::~pqFisheyeLensReadout()
{
  this->setInteractor(nullptr);
}

//-----------------------------------------------------------------------------
void pqFisheyeLensReadout::setInteractor(vtkRenderWindowInteractor* interactor)
{
  if (interactor == this->Interactor && (interactor || this->Observers.empty()))
  {
    return;
  }
  if (this->Interactor)
  {
    for (unsigned long observer : this->Observers)
    {
      this->Interactor->RemoveObserver(observer);
    }
  }
  this->Observers.clear();
  this->Interactor = interactor;
  if (interactor)
  {
    // Above the widgets' priority: a drag that the lens widget takes still moves the read-out.
    for (unsigned long event : { vtkCommand::MouseMoveEvent, vtkCommand::LeaveEvent })
    {
      this->Observers.push_back(
        interactor->AddObserver(event, this, &pqFisheyeLensReadout::onMouseEvent, 10.0f));
    }
  }
  this->CursorOnSlice = false;
  this->Pending = false;
  this->show(nullptr);
}

//-----------------------------------------------------------------------------
void pqFisheyeLensReadout::onMouseEvent(
  vtkObject* vtkNotUsed(caller), unsigned long event, void* vtkNotUsed(callData))
{
  const bool wasOnSlice = this->CursorOnSlice;
  this->CursorOnSlice = event == vtkCommand::MouseMoveEvent && this->Interactor &&
    this->CursorToPoint &&
    this->CursorToPoint(this->Interactor->GetEventPosition(), this->CursorPoint);
  if (!this->CursorOnSlice)
  {
    this->Pending = false;
    if (wasOnSlice)
    {
      this->show(nullptr);
    }
    return;
  }
  if (this->Throttle->isActive())
  {
    this->Pending = true;
    return;
  }
  this->refresh();
  this->Throttle->start();
}

//-----------------------------------------------------------------------------
void pqFisheyeLensReadout::refresh()
{
  double result[vtkFisheyeSliceFilter::ProbeResultSize];
  if (!this->CursorOnSlice || !this->Filter || !this->Filter->GetSession() ||
    !this->Filter->Probe(this->CursorPoint, result))
  {
    this->show(nullptr);
    return;
  }
  this->show(result);
}

//-----------------------------------------------------------------------------
void pqFisheyeLensReadout::show(const double* result)
{
  const QString none = QString::fromUtf8("\u2014");
  auto number = [&](double value)
  { return std::isfinite(value) ? QString::number(value, 'g', 7) : none; };
  auto triple = [&](const double* v)
  { return QString("%1, %2, %3").arg(number(v[0]), number(v[1]), number(v[2])); };
  QString texts[4] = { none, none, none, none };
  if (result)
  {
    texts[0] = triple(result + 1);
    texts[1] = triple(result + 4);
    texts[2] = number(result[7]);
    const double areal = result[8];
    if (std::isfinite(areal) && areal > 0.0)
    {
      texts[3] = tr("%1 (area), %2 (linear)")
                   .arg(QString::number(areal, 'f', 3), QString::number(std::sqrt(areal), 'f', 3));
    }
  }
  for (size_t i = 0; i < this->Labels.size(); ++i)
  {
    if (this->Labels[i])
    {
      this->Labels[i]->setText(texts[i]);
    }
  }
}
