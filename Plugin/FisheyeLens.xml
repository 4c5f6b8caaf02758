<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- vtkSMFisheyeSliceFilterProxy (Plugin/Remoting): a new Slice Orientation brings its lens
         defaults in pvpython too. -->
    <FisheyeSliceFilterProxy name="FisheyeSliceFilter"
                             class="vtkFisheyeSliceFilter"
                             label="Fisheye Slice Filter">
      <Documentation
        short_help="Fish-eye lens on a slice of an image: magnifies a feature in place."
        long_help="Magnifies a disc of an axis-aligned image slice in place while keeping its context (thin-plate-spline fish-eye lens).">
        Fisheye Slice Filter looks at one axis-aligned slice of an image (a CT volume, say)
        through a fish-eye lens: the disc of radius Inner Radius around Center is shown enlarged
        to the disc of radius Radius, and the distortion fades out around it, so small pores,
        cracks and fibres become visible in place without losing their surroundings. The lens is
        the thin-plate spline of 32 landmarks of the thesis "Fish-eye lens for CT slice views",
        solved in the slice's own 2D coordinates so that XY, YZ and XZ slices behave the same.
        All point-data arrays are warped; cell data is dropped. Output Mode Slice gives the one
        slice, lying exactly where it lies in the input; Volume warps every slice along the
        normal with the same lens.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>
          The image to look at through the lens: a volume (3D image) or a single slice.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="SliceOrientation"
                         label="Slice Orientation"
                         command="SetSliceOrientation"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="XY" />
          <Entry value="1" text="YZ" />
          <Entry value="2" text="XZ" />
        </EnumerationDomain>
        <Documentation>
          Plane of the slice: XY (normal z), YZ (normal x) or XZ (normal y). The lens lives in
          this plane; u and v are its in-plane axes (x, y), (y, z) or (x, z).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SliceIndexRangeInfo"
                         command="GetSliceIndexRange"
                         information_only="1"
                         number_of_elements="2"
                         default_values="0 0">
        <SimpleIntInformationHelper />
        <Documentation>
          First and last index of the input along the slice normal (read from the input).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SliceIndex"
                         label="Slice Index"
                         command="SetSliceIndex"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" default_mode="mid">
          <RequiredProperties>
            <Property name="SliceIndexRangeInfo" function="RangeInfo" />
          </RequiredProperties>
        </IntRangeDomain>
        <Documentation>
          Index of the slice along the normal (structured index, not world units). Defaults to
          the middle slice of the input; values outside the input's range are clamped with a
          warning.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="InputBoundsInfo"
                            command="GetInputBounds"
                            information_only="1"
                            number_of_elements="6"
                            default_values="0 0 0 0 0 0">
        <SimpleDoubleInformationHelper />
        <Documentation>
          World bounds of the input (xmin, xmax, ymin, ymax, zmin, zmax), read from the input.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Center"
                            label="Center"
                            command="SetCenter"
                            number_of_elements="3"
                            default_values="0 0 0">
        <DoubleRangeDomain name="range" default_mode="mid">
          <RequiredProperties>
            <Property name="InputBoundsInfo" function="RangeInfo" />
          </RequiredProperties>
        </DoubleRangeDomain>
        <Documentation>
          Centre of the lens in world coordinates. The component along the slice normal is
          ignored, so the same centre serves every slice. Defaults to the centre of the input's
          bounds. Must be finite.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RadiusInfo"
                            command="GetRadiusDefault"
                            information_only="1"
                            number_of_elements="2"
                            default_values="0 0">
        <SimpleDoubleInformationHelper />
        <Documentation>
          Default lens radius for this input and orientation (both values equal).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Radius"
                            label="Radius"
                            command="SetRadius"
                            number_of_elements="1"
                            default_values="-1">
        <DoubleRangeDomain name="range" default_mode="min">
          <RequiredProperties>
            <Property name="RadiusInfo" function="RangeInfo" />
          </RequiredProperties>
        </DoubleRangeDomain>
        <Documentation>
          Radius R of the lens in world units: the disc that shows the magnified data. Defaults
          to the thesis' 80 pixels (a pixel being the smaller in-plane spacing), at most 0.4 of
          the slice's shorter side. Must be greater than 0.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="InnerRadiusInfo"
                            command="GetInnerRadiusDefault"
                            information_only="1"
                            number_of_elements="2"
                            default_values="0 0">
        <SimpleDoubleInformationHelper />
        <Documentation>
          Default inner radius for this input and orientation (both values equal).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="InnerRadius"
                            label="Inner Radius"
                            command="SetInnerRadius"
                            number_of_elements="1"
                            default_values="-1">
        <DoubleRangeDomain name="range" default_mode="min">
          <RequiredProperties>
            <Property name="InnerRadiusInfo" function="RangeInfo" />
          </RequiredProperties>
        </DoubleRangeDomain>
        <Documentation>
          Inner radius Ri in world units. Thesis TPS: the input disc of radius Ri is shown
          enlarged to the lens disc of radius Radius; smaller is stronger magnification, equal to
          Radius is no magnification; greater than 0 and not greater than Radius. Linear and
          Gaussian: the radius of the flat top shown at uniform Magnification; greater than 0
          and less than Radius. Sarkar-Brown: unused. Defaults to Radius * 70 / 80 (the thesis'
          70 of 80 pixels).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="LensEnabled"
                         label="Lens Enabled"
                         command="SetLensEnabled"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          When off, the slice (or volume) passes through unwarped and no spline is solved; the
          lens settings are kept for when it is turned on again.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Profile"
                         label="Profile"
                         command="SetProfile"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Thesis TPS" />
          <Entry value="1" text="Linear" />
          <Entry value="2" text="Gaussian" />
          <Entry value="3" text="Sarkar-Brown" />
        </EnumerationDomain>
        <Documentation>
          The lens' shape. Thesis TPS (the default): the thesis' thin-plate spline through 32
          landmarks; the ring Radius shows the input ring Inner Radius; it moves the whole slice
          a little (not local) and ignores Magnification. Linear and Gaussian: round lenses with
          a flat top of radius Inner Radius shown at uniform magnification Magnification, then a
          straight (Linear) or smooth raised-cosine (Gaussian) return to the unlensed slice at
          Radius. Sarkar-Brown: the graphical fisheye of Sarkar and Brown with distortion
          Magnification - 1 (Inner Radius unused). With Linear, Gaussian and Sarkar-Brown every
          point at or beyond Radius is exactly the unlensed slice, and the lens costs about a
          copy of the slice. In the Lens group a change applies at once; choosing Linear or
          Gaussian moves an Inner Radius that is not inside the lens one pixel in (the flat top
          must be smaller than Radius).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Magnification"
                            label="Magnification"
                            command="SetMagnification"
                            number_of_elements="1"
                            default_values="2">
        <DoubleRangeDomain name="range" min="1" max="16" />
        <Documentation>
          Centre magnification of the Linear, Gaussian and Sarkar-Brown profiles, from 1 (no
          magnification) to 16; default 2. Linear and Gaussian show their flat top (Inner
          Radius) magnified uniformly by this factor. Thesis TPS ignores it: its magnification
          follows from Radius and Inner Radius. In the render view Ctrl + multiplies it by 1.25
          and Ctrl - divides it by 1.25 (radial profiles only).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="SourceCoordinates"
                         label="Source Coordinates"
                         command="SetSourceCoordinates"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          When on, the output carries the point arrays FisheyeSourcePoint (the true world
          position in the input that each output point shows) and FisheyeMagnification (the
          local areal magnification there: 1 where the slice is unlensed, Magnification squared
          at the centre of a radial lens). Hover read-outs, Probe Location and Plot Over Line on
          the lens output then report where each value really comes from. Off by default (they
          cost 32 bytes per output point).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ProbePoint"
                            label="Probe Point"
                            command="SetProbePoint"
                            number_of_elements="3"
                            default_values="0 0 0"
                            panel_visibility="never">
        <Documentation>
          A world point on the output slice whose source Probe Result reports (for read-outs
          under the cursor; setting it does not re-run the filter).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ProbeResult"
                            command="GetProbeResult"
                            number_of_elements="9"
                            default_values="0 0 0 0 0 0 0 0 0"
                            information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>
          Where the output point at Probe Point shows the input from, for the last update's
          lens: on the slice (1) or not (0), the true world position x, y, z, the nearest input
          voxel's indices i, j, k, the input's value there (active scalars, component 0) and the
          local areal magnification. Gathered from every rank of a distributed server (the value
          from the rank whose piece holds the voxel).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Interpolation"
                         label="Interpolation"
                         command="SetInterpolation"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest" />
          <Entry value="1" text="Linear" />
          <Entry value="2" text="Cubic" />
        </EnumerationDomain>
        <Documentation>
          How the warped slice is sampled from the input: Nearest (shows the voxels as blocks),
          Linear (bilinear, the default) or Cubic (Catmull-Rom; integer data is rounded and
          clamped to its type's range).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OutputMode"
                         label="Output Mode"
                         command="SetOutputMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Slice" />
          <Entry value="1" text="Volume" />
          <Entry value="2" text="Slice in Volume" />
        </EnumerationDomain>
        <Documentation>
          Slice: the one slice at Slice Index, with the input's origin and spacing, lying
          exactly on the original; only that slice is requested from upstream. Volume: every
          slice along the normal warped by the same 2D lens; the output has the input's extent.
          Slice in Volume: the input's extent with only the slice at Slice Index warped, every
          other slice as in the input; this is what the Orthographic Slice View shows the lens
          with (it cuts the data at its slice position itself, and a one-slice image has nothing
          to cut). The output is a copy of the volume: a lens move rewrites only the lens slice of
          that copy when nothing else holds it (pvpython, pipelines), but a view showing it
          holds it, so in ParaView's views every lens move copies the volume again.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfThreads"
                         label="Number Of Threads"
                         command="SetNumberOfThreads"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024" />
        <Documentation>
          Threads for the lens' per-pixel work; 0 (the default) uses every core. The filter
          runs its own threads, whatever ParaView's SMP backend is.
        </Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Slice">
        <Property name="SliceOrientation" />
        <Property name="SliceIndex" />
        <Property name="OutputMode" />
      </PropertyGroup>
      <PropertyGroup label="Lens" panel_widget="InteractiveFisheyeLens">
        <Property function="LensEnabled" name="LensEnabled" />
        <Property function="Center" name="Center" />
        <Property function="Radius" name="Radius" />
        <Property function="InnerRadius" name="InnerRadius" />
        <Property function="Profile" name="Profile" />
        <Property function="Magnification" name="Magnification" />
        <Property function="Input" name="Input" />
        <Documentation>
          The lens, with an interactive widget in the render view (in the Orthographic Slice View:
          in the pane of Slice Orientation): drag inside the lens to move
          it, drag its outline to change Radius and its inner ring to change Inner Radius (not
          shown for Sarkar-Brown, which does not use it); key O toggles the lens at the cursor
          (it then follows the mouse), + / - change Radius and Ctrl + / Ctrl - the
          magnification: for Thesis TPS by changing Inner Radius (2 pixels), for the radial
          profiles by multiplying Magnification by 1.25 or dividing it by 1.25 (within 1 to
          16). The lens changes apply at once, without Apply, one undo step each. While the
          widget is shown, the group reads out the true source of the pixel under the mouse
          pointer: its world position in the input, the nearest voxel, the input's value there
          and the local magnification. The widget lies in the plane of Slice Orientation and
          Slice Index.
        </Documentation>
      </PropertyGroup>
      <PropertyGroup label="Sampling">
        <Property name="Interpolation" />
        <Property name="SourceCoordinates" />
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Fisheye Lens" />
      </Hints>
    </FisheyeSliceFilterProxy>
  </ProxyGroup>
  <!-- The interactive lens: the representation (drawing, picking), the widget (events) and the
       ParaView widget representation that pairs them; pqFisheyeLensPropertyWidget creates it for
       the filter's "Lens" property group. -->
  <ProxyGroup name="3d_widget_representations">
    <Proxy name="FisheyeLensRepresentation" class="vtkFisheyeLensRepresentation">
      <Documentation>
        Draws the fish-eye lens in its slice plane (orange outline at Radius, thinner ring at
        Inner Radius unless the profile is Sarkar-Brown, centre cross) and maps mouse motion to
        lens changes.
      </Documentation>
      <IntVectorProperty name="Visibility" command="SetVisibility"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Whether the widget's representation is drawn.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PlaceWidget" command="PlaceWidget" argument_is_array="1"
                            number_of_elements="6" default_values="none">
        <DoubleRangeDomain name="range" />
        <Documentation>
          Image bounds to place the lens in: sets Image Bounds and centres the lens on the slice.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SliceOrientation" command="SetSliceOrientation"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="XY" />
          <Entry value="1" text="YZ" />
          <Entry value="2" text="XZ" />
        </EnumerationDomain>
        <Documentation>Plane of the slice the lens lives in (the filter's Slice Orientation).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SlicePosition" command="SetSlicePosition"
                            number_of_elements="1" default_values="0">
        <Documentation>
          World coordinate of the slice plane along its normal (origin + Slice Index * spacing).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ImageBounds" command="SetImageBounds" argument_is_array="1"
                            number_of_elements="6" default_values="0 1 0 1 0 1">
        <Documentation>World bounds of the filter's input image; they give the slice frame.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ImageSpacing" command="SetImageSpacing" argument_is_array="1"
                            number_of_elements="3" default_values="1 1 1">
        <Documentation>Spacing of the input image; the smaller in-plane spacing is the pixel size.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" argument_is_array="1"
                            number_of_elements="3" default_values="0 0 0"
                            information_property="CenterInfo">
        <DoubleRangeDomain name="range" />
        <Documentation>Lens centre in world coordinates.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CenterInfo" command="GetCenter" information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>The lens centre as the widget has it (after a drag or a key).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius"
                            number_of_elements="1" default_values="80"
                            information_property="RadiusInfo">
        <DoubleRangeDomain name="range" />
        <Documentation>Lens radius in world units.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiusInfo" command="GetRadius" information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>The lens radius as the widget has it.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="InnerRadius" command="SetInnerRadius"
                            number_of_elements="1" default_values="70"
                            information_property="InnerRadiusInfo">
        <DoubleRangeDomain name="range" />
        <Documentation>Inner radius in world units (smaller is stronger magnification).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="InnerRadiusInfo" command="GetInnerRadius" information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>The inner radius as the widget has it.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Profile" command="SetProfile"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Thesis TPS" />
          <Entry value="1" text="Linear" />
          <Entry value="2" text="Gaussian" />
          <Entry value="3" text="Sarkar-Brown" />
        </EnumerationDomain>
        <Documentation>
          The filter's lens profile: what the inner ring is (Thesis TPS: the ring shown on the
          outline; Linear, Gaussian: the flat top; Sarkar-Brown: none, not drawn) and what
          Ctrl + / Ctrl - change (Inner Radius for Thesis TPS, Magnification otherwise).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Magnification" command="SetMagnification"
                            number_of_elements="1" default_values="2"
                            information_property="MagnificationInfo">
        <DoubleRangeDomain name="range" />
        <Documentation>Centre magnification of the radial profiles (Ctrl + / Ctrl - scale it by 1.25).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MagnificationInfo" command="GetMagnification" information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>The magnification as the widget has it.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LensEnabled" command="SetLensVisibility"
                         number_of_elements="1" default_values="1"
                         information_property="LensEnabledInfo">
        <BooleanDomain name="bool" />
        <Documentation>Whether the lens is on (drawn and grabbable); key O toggles it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LensEnabledInfo" command="GetLensVisibility" information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>Whether the lens is on, as the widget has it.</Documentation>
      </IntVectorProperty>
    </Proxy>
  </ProxyGroup>

  <ProxyGroup name="3d_widgets">
    <Proxy name="FisheyeLensWidget" class="vtkFisheyeLensWidget"
           base_proxygroup="3d_widgets" base_proxyname="WidgetBase">
      <Documentation>
        The lens' event handling: left drags, key O (follow-cursor toggle), + / - and
        Ctrl + / Ctrl -.
      </Documentation>
      <IntVectorProperty name="FollowCursor" command="SetFollowCursor"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Whether the lens follows the mouse without a button held (key O switches it).
        </Documentation>
      </IntVectorProperty>
    </Proxy>
  </ProxyGroup>

  <ProxyGroup name="representations">
    <NewWidgetRepresentationProxy name="FisheyeLensWidgetRepresentation"
                                  class="vtkFisheyeLens3DWidgetRepresentation">
      <Documentation>
        The fish-eye lens widget as ParaView shows it: in a render view's main renderer, in an
        Orthographic Slice View in the pane that looks along the lens' slice normal.
      </Documentation>
      <IntVectorProperty name="Enabled" command="SetEnabled"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Enable or disable the widget's interaction.</Documentation>
      </IntVectorProperty>
      <SubProxy>
        <Proxy name="Prop" proxygroup="3d_widget_representations"
               proxyname="FisheyeLensRepresentation" />
        <ExposedProperties>
          <Property name="Visibility" />
          <Property name="PlaceWidget" />
          <Property name="SliceOrientation" />
          <Property name="SlicePosition" />
          <Property name="ImageBounds" />
          <Property name="ImageSpacing" />
          <Property name="Center" />
          <Property name="CenterInfo" />
          <Property name="Radius" />
          <Property name="RadiusInfo" />
          <Property name="InnerRadius" />
          <Property name="InnerRadiusInfo" />
          <Property name="Profile" />
          <Property name="Magnification" />
          <Property name="MagnificationInfo" />
          <Property name="LensEnabled" />
          <Property name="LensEnabledInfo" />
        </ExposedProperties>
      </SubProxy>
      <SubProxy>
        <Proxy name="Widget" proxygroup="3d_widgets" proxyname="FisheyeLensWidget" />
        <ExposedProperties>
          <Property name="FollowCursor" />
        </ExposedProperties>
      </SubProxy>
    </NewWidgetRepresentationProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
