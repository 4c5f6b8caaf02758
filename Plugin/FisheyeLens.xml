<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="FisheyeSliceFilter"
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
          Inner radius Ri in world units: the input disc of radius Ri is shown enlarged to the
          lens disc of radius Radius. Smaller is stronger magnification; equal to Radius is no
          magnification. Defaults to Radius * 70 / 80 (the thesis' 70 of 80 pixels). Must be
          greater than 0 and not greater than Radius.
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
        </EnumerationDomain>
        <Documentation>
          Slice: the one slice at Slice Index, with the input's origin and spacing, lying
          exactly on the original; only that slice is requested from upstream. Volume: every
          slice along the normal warped by the same 2D lens; the output has the input's extent.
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
      <PropertyGroup label="Lens">
        <Property name="LensEnabled" />
        <Property name="Center" />
        <Property name="Radius" />
        <Property name="InnerRadius" />
        <Property name="Interpolation" />
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Fisheye Lens" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
