<?xml version="1.0" ?>
<!-- pv.FisheyeLensTrace: Python trace records what the lens widget changes. Starts the lens with
     the toolbar button on the small phantom, drops it with a left click, applies; starts a trace
     (Tools > Start Trace, OK), makes the lens larger with + in the view and drags it, applies,
     stops the trace and checks the trace's text in the script editor: one block per stroke (the
     live lens traces each stroke: the key's Radius and InnerRadius, then the drag's Center) with
     what the key and the drag made them (the same values the panel shows, checked before). The view is compared with Data/Baseline/FisheyeLensTrace.png.
     Written for ParaView 5.11: on 5.12 and later the test plays a copy with that version's trace
     header and closing comment (Plugin/Testing/CMakeLists.txt). -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar/menuTools" command="activate" arguments="actionTesting_Window_Size" />
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/phantom-small.mhd" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/Fisheye Lens/1QToolButton0" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.3,0.3,0,0,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mousePress" arguments="(0.3,0.3,1,1,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseRelease" arguments="(0.3,0.3,1,0,0)" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menuTools" command="activate" arguments="actionToolsStartStopTrace" />
  <pqevent object="TraceOptionsDialog/widget/OKButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport/1QVTKOpenGLNativeWidget0" command="keyEvent" arguments="6:43:0:+:0:1" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mousePress" arguments="(0.3,0.3,1,1,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.35,0.32,1,1,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.4,0.35,1,1,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseRelease" arguments="(0.4,0.35,1,0,0)" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/InteractiveFisheyeLens/radius" property="text" arguments="940.8000000000001" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menuTools" command="activate" arguments="actionToolsStartStopTrace" />
  <pqcheck object="pqClientMainWindow/1pqPythonScriptEditor0/1pqPythonTabWidget0/qt_tabwidget_stackedwidget/1pqPythonTextArea0/1QTextEdit0" property="plainText" arguments="# trace generated using paraview version 5.11.0&#10;#import paraview&#10;#paraview.compatibility.major = 5&#10;#paraview.compatibility.minor = 11&#10;&#10;#### import the simple module from the paraview&#10;from paraview.simple import *&#10;#### disable automatic camera reset on &#x27;Show&#x27;&#10;paraview.simple._DisableFirstRenderCameraReset()&#10;&#10;# get active source.&#10;fisheyeSliceFilter1 = GetActiveSource()&#10;&#10;# Properties modified on fisheyeSliceFilter1&#10;fisheyeSliceFilter1.Radius = 940.8000000000001&#10;fisheyeSliceFilter1.InnerRadius = 836.325&#10;&#10;# Properties modified on fisheyeSliceFilter1&#10;fisheyeSliceFilter1.Center = [749.2482106653158, 147.0, 1478.1526243575363]&#10;&#10;# get active view&#10;renderView1 = GetActiveViewOrCreate(&#x27;RenderView&#x27;)&#10;&#10;#================================================================&#10;# addendum: following script captures some of the application&#10;# state to faithfully reproduce the visualization during playback&#10;#================================================================&#10;&#10;# get layout&#10;layout1 = GetLayout()&#10;&#10;#--------------------------------&#10;# saving layout sizes for layouts&#10;&#10;# layout/tab size in pixels&#10;layout1.SetSize(300, 300)&#10;&#10;#-----------------------------------&#10;# saving camera placements for views&#10;&#10;# current camera placement for renderView1&#10;renderView1.InteractionMode = &#x27;2D&#x27;&#10;renderView1.CameraPosition = [1044.75, -5561.656200660058, 1044.75]&#10;renderView1.CameraFocalPoint = [1044.75, 147.0, 1044.75]&#10;renderView1.CameraViewUp = [0.0, 0.0, 1.0]&#10;renderView1.CameraParallelScale = 1477.5089466734203&#10;&#10;#--------------------------------------------&#10;# uncomment the following to render all views&#10;# RenderAllViews()&#10;# alternatively, if you want to write images, you can use SaveScreenshot(...)." />
  <!-- Save the trace (Ctrl+S, into the test directory): the editor then closes with ParaView
       without asking whether to save it. -->
  <pqevent object="pqClientMainWindow/1pqPythonScriptEditor0/1pqPythonTabWidget0/qt_tabwidget_stackedwidget/1pqPythonTextArea0/1QTextEdit0" command="keyEvent" arguments="6:83:67108864:S:0:1" />
  <pqevent object="pqClientMainWindow/1pqPythonScriptEditor0/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/FisheyeLensTrace-trace.py" />
</pqevents>
