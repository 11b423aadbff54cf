<ServerManagerConfiguration>
  <!-- vtkRAP's filters and sources in ParaView's menus (category "RAP").
       Each property is the class's setter of the same meaning; defaults are
       the class's (see the headers in Filters/, Rendering/ and Plugin/Module/). -->
  <ProxyGroup name="sources">
    <SourceProxy name="RAPPatternSource" class="vtkRAPPatternSource" label="RAP Patterns">
      <Documentation short_help="The RAP tiles: one image slice per direction."
                     long_help="vtkRAPPatternSource: repeated asymmetric pattern tiles.">
        A 3D image of RGBA tiles, one slice per motion direction, of the four
        bands of Kitaoka's optimized Fraser-Wilcox illusion (black, dark,
        white, light) around an element of the chosen shape. vtkRAPMapper
        (and the RAP Surface representation) use such a set.
      </Documentation>
      <IntVectorProperty name="PatternType" command="SetPatternType"
                         number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Circle"/>
          <Entry value="1" text="Quad"/>
          <Entry value="2" text="Nested quad"/>
          <Entry value="3" text="Diamond"/>
        </EnumerationDomain>
        <Documentation>Shape of the element inside each tile.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution"
                         number_of_elements="1" default_values="64">
        <IntRangeDomain name="range" min="8" max="1024"/>
        <Documentation>Texels along each side of a tile.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfDirections" command="SetNumberOfDirections"
                         number_of_elements="1" default_values="36">
        <IntRangeDomain name="range" min="1" max="360"/>
        <Documentation>Precomputed motion directions (slices): 36 is one every 10 degrees.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BandWidths" command="SetBandWidths"
                            number_of_elements="4" default_values="1 2 1 2">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Relative widths of the black, dark, white and light bands along the motion.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BlackColor" command="SetBlackColor" number_of_elements="3"
                            default_values="0 0 0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        
        <Documentation>Colour of the black band (sRGB).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DarkColor" command="SetDarkColor" number_of_elements="3"
                            default_values="0.156863 0.411765 1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>Colour of the dark (blue) band.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WhiteColor" command="SetWhiteColor" number_of_elements="3"
                            default_values="1 1 1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>Colour of the white band.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LightColor" command="SetLightColor" number_of_elements="3"
                            default_values="0.819608 0.827451 0.070588" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>Colour of the light (yellow) band.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseLightBackground" command="SetUseLightBackground"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>The surround of the element is the light band; off: BackgroundColor.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BackgroundColor" command="SetBackgroundColor" number_of_elements="3"
                            default_values="0.5 0.5 0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>Surround colour when UseLightBackground is off.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NestingScale" command="SetNestingScale" number_of_elements="1"
                            default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.05" max="0.95"/>
        <Documentation>Nested quad: size of the inner element relative to the outer one's body.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="RAP"/></Hints>
    </SourceProxy>

    <SourceProxy name="RAPFlowerSource" class="vtkRAPFlowerSource" label="RAP Flower">
      <Documentation short_help="vtkRAP's built-in model: a flower-like surface with crests.">
        The surface rap-illusion renders without arguments: petals with
        sharp ridges and valleys, a good first input for Crest Lines.
      </Documentation>
      <IntVectorProperty name="NumberOfPetals" command="SetNumberOfPetals"
                         number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="64"/>
      </IntVectorProperty>
      <Hints><ShowInMenu category="RAP"/></Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="RAPPrincipalCurvatures" class="vtkPVPrincipalCurvatures"
                 label="Principal Curvatures">
      <Documentation short_help="Principal curvatures, directions, tensor and derivatives per point."
                     long_help="vtkPrincipalCurvatures: per-point shape operator by per-face fitting.">
        Estimates the shape operator at every point of a surface (Rusinkiewicz
        2004) and the derivatives of the principal curvatures along their
        directions. Adds point arrays MaxCurvature, MinCurvature,
        MaxCurvatureDirection, MinCurvatureDirection, CurvatureTensor (9
        components, a line field for Tensor Field Propagate or RAP Orient),
        MaxCurvatureDerivative and MinCurvatureDerivative. Crest Lines reads
        them when present.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>A polygonal surface.</Documentation>
      </InputProperty>
      <IntVectorProperty name="SmoothingIterations" command="SetSmoothingIterations"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>One-ring smoothing passes of the curvature tensor (0: none). Crest Lines uses 2 when it computes curvatures itself.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeDerivatives" command="SetComputeDerivatives"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Compute the curvature derivatives (needed by Crest Lines); off writes zeros.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="RAP"/></Hints>
    </SourceProxy>

    <SourceProxy name="RAPCrestLines" class="vtkPVCrestLines" label="Crest Lines">
      <Documentation short_help="Ridge and valley lines (and feature edges) as polylines on the surface."
                     long_help="vtkCrestLines: the salient curves of the RAP pipeline.">
        Ridges and valleys where the derivative of the dominant principal
        curvature along its own direction crosses zero (Ohtake et al. 2004),
        and, optionally, chains of sharp feature edges. Output: polylines on
        the surface with cell arrays CrestType (1 ridge, 2 valley, 3 feature
        edge), CrestStrength, CrestLength and CurveId (0 strongest). Give
        them to Tensor Field Propagate and RAP Orient as their curves. Uses
        the arrays of Principal Curvatures when the input has them.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>A polygonal surface.</Documentation>
      </InputProperty>
      <IntVectorProperty name="ExtractRidges" command="SetExtractRidges"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Convex crests: maxima of the maximum curvature.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExtractValleys" command="SetExtractValleys"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Concave crests: minima of the minimum curvature.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExtractFeatureEdges" command="SetExtractFeatureEdges"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Chains of edges sharper than FeatureAngle (CAD-like meshes).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle"
                            number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Dihedral angle (degrees) above which an edge is a feature edge.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumStrength" command="SetMinimumStrength"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Lines weaker than this CrestStrength (integral of the curvature along the line) are dropped.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumLength" command="SetMinimumLength"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Lines shorter than this (world units) are dropped.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Scale" command="SetScale"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The size (world units) of the smallest crest worth a line; 0: every crest of the mesh as it is. Above twice the mean edge, the crests are found on a copy of the surface smoothed to that size (windowed-sinc), so that scan texture and noise make none, and laid back on the surface's own edges. For a picture, about one or two RAPs on the surface.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingIterations" command="SetSmoothingIterations"
                         number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Curvature smoothing passes when the curvatures are computed here.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="RAP"/></Hints>
    </SourceProxy>

    <SourceProxy name="RAPTensorFieldPropagate" class="vtkPVTensorFieldPropagate"
                 label="Tensor Field Propagate">
      <Documentation short_help="A smooth line, vector or cross field from salient curves and/or an array."
                     long_help="vtkTensorFieldPropagate: Laplace propagation of a tangential tensor field.">
        Propagates a smooth tangential field over the surface from the curves
        on the second input (Crest Lines or your own polylines: the field runs
        along them) and/or a point array (vectors, or 6- or 9-component
        symmetric tensors such as a stress, projected to the tangent plane).
        Adds point arrays FieldTensor (9 components), FieldDirection and
        FieldMagnitude and a cell array SingularityIndex.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" optional="1"/>
        <InputArrayDomain name="guidance_array" attribute_type="point" number_of_components="3,6,9" optional="1"/>
        <Documentation>The surface.</Documentation>
      </InputProperty>
      <InputProperty name="Curves" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Polylines on or near the surface (Crest Lines' output) that the field follows.</Documentation>
      </InputProperty>
      <!-- Input arrays 0 (guidance) and 1 (mask) through SetInputArrayToProcess, as
           ParaView's own filters choose theirs; "None" asks for none. -->
      <StringVectorProperty name="GuidanceArray" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values_delimiter=";" default_values="0;0;0;0;None">
        <ArrayListDomain name="array_list" input_domain_name="guidance_array" none_string="None">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Hints><NoDefault/></Hints>
        <Documentation>Point array guiding the field (3-vectors, or 6- or 9-component tensors); None: the curves only.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Symmetry" command="SetSymmetry"
                         number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Vector field"/>
          <Entry value="2" text="Line field"/>
          <Entry value="4" text="Cross field"/>
        </EnumerationDomain>
        <Documentation>Symmetry of the field: a vector keeps its sign, a line has none, a cross has four arms.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Fallback" command="SetFallback"
                         number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None (error)"/>
          <Entry value="1" text="Smoothest field"/>
          <Entry value="2" text="Principal curvature"/>
        </EnumerationDomain>
        <Documentation>What a connected part without curves or guidance gets.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ConstraintMask" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values_delimiter=";" default_values="1;0;0;0;None"
                            panel_visibility="advanced">
        <ArrayListDomain name="array_list" input_domain_name="input_array" none_string="None">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Hints><NoDefault/></Hints>
        <Documentation>Point array whose non-zero values make the guidance a hard constraint there.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="SoftGuidance" command="SetSoftGuidance"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Use the guidance array softly where it is not a hard constraint.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ResolveZeroLines" command="SetResolveZeroLines"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Turn line and cross fields from curves continuously across their zero lines (flat faces between perpendicular curves), where they would jump by 90 degrees; the tiles then bend with the field.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingWeight" command="SetSmoothingWeight"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Smoothness against soft guidance: 0 reproduces it, larger values smooth over about sqrt(weight) edges.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CurveTolerance" command="SetCurveTolerance"
                            number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest distance of a curve point from the surface, relative to its bounding-box diagonal.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Solver" command="SetSolver" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Direct (Cholesky)"/>
          <Entry value="2" text="Multilevel (CG + multigrid)"/>
        </EnumerationDomain>
        <Documentation>Linear solver; Automatic is direct up to DirectSolverMaximumSize unknowns.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DirectSolverMaximumSize" command="SetDirectSolverMaximumSize"
                         number_of_elements="1" default_values="5000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="SolverTolerance" command="SetSolverTolerance"
                            number_of_elements="1" default_values="1e-5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-15" max="1"/>
        <Documentation>Multilevel solver: relative residual to reach.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations"
                         number_of_elements="1" default_values="500" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
      </IntVectorProperty>
      <Hints><ShowInMenu category="RAP"/></Hints>
    </SourceProxy>

    <SourceProxy name="RAPOrient" class="vtkPVRAPOrient" label="RAP Orient">
      <Documentation short_help="Oriented RAP tiles along a field, opposite across the salient curves."
                     long_help="vtkRAPOrient: from a vector, line or cross field to oriented RAP tile coordinates.">
        Chooses one motion direction per region of a line (or cross) field,
        turned across the salient curves of the second input along their
        whole length (open curves continued along the field), and gives
        every cell RAP tile coordinates (RAPCornerCoordinates, RAPSlice,
        RAPSign, RAPSingular, RegionId, RAPMotion, point RAPDirection) for the
        RAP Surface representation. Output 1: the cuts where the motion
        turns; output 2: the curves as the mesh edges they were snapped to.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="3,6,9"/>
        <Documentation>The surface with a point field (Tensor Field Propagate's output).</Documentation>
      </InputProperty>
      <InputProperty name="Curves" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Salient curves (Crest Lines' output or your polylines) across which the motion turns.</Documentation>
      </InputProperty>
      <!-- Input array 0 through SetInputArrayToProcess, as ParaView's own filters. -->
      <StringVectorProperty name="Field" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values_delimiter=";" default_values="0;0;0;0;FieldTensor">
        <ArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <!-- The class's default (Tensor Field Propagate's output), not the first array listed. -->
        <Hints><NoDefault/></Hints>
        <Documentation>Point field: 3-vectors, or 6- or 9-component symmetric tensors (FieldTensor, or FieldDirection when there is no FieldTensor).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Symmetry" command="SetSymmetry" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Vector field"/>
          <Entry value="2" text="Line field"/>
          <Entry value="4" text="Cross field"/>
        </EnumerationDomain>
        <Documentation>Symmetry of the field.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BoundaryTurn" command="SetBoundaryTurn"
                            number_of_elements="1" default_values="180">
        <DoubleRangeDomain name="range" min="0" max="360"/>
        <Documentation>Turn of the motion across the curves, degrees (180: opposite); a multiple of 360 / symmetry.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TilingMode" command="SetTilingMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="One RAP per quad"/>
          <Entry value="2" text="Field aligned"/>
        </EnumerationDomain>
        <Documentation>Automatic: one RAP per quad on all-quad meshes, else field-aligned stripes.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RAPSize" label="RAP Size" command="SetRAPSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Object-space length of one tile (field-aligned tiling); 0: 1/40 of the bounding-box diagonal.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CurveTolerance" command="SetCurveTolerance"
                            number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest distance of a curve point from the surface, relative to its bounding-box diagonal (as in Tensor Field Propagate).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfDirections" command="SetNumberOfDirections"
                         number_of_elements="1" default_values="36" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="360"/>
        <Documentation>Direction slices of the pattern set (RAPSlice's range).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StripeIterations" command="SetStripeIterations"
                         number_of_elements="1" default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumRegionArea" command="SetMinimumRegionArea"
                            number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Regions smaller than this many tile areas join a neighbour.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumRegionWidth" command="SetMinimumRegionWidth"
                            number_of_elements="1" default_values="0.3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Regions narrower than this many tile lengths join a neighbour.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Surface" index="0"/>
      <OutputPort name="Cuts" index="1"/>
      <OutputPort name="Curve Edges" index="2"/>
      <Hints>
        <ShowInMenu category="RAP"/>
        <RepresentationType view="RenderView" type="RAP Surface" port="0"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="RAPFlowAdjust" class="vtkPVFlowAdjust" label="RAP Flow Adjust">
      <Documentation short_help="Turns whole regions so that neighbours flow opposite ways in a view."
                     long_help="vtkFlowAdjust with the view's camera as properties.">
        Judges the view (the camera properties, copied from the render view)
        in a software item buffer of ImageSize pixels, turns regions of RAP
        Orient's output where that shows more opposite flow across region
        boundaries (the paper's Eqs. 2-3) and, with the curve edges (RAP
        Orient's output 2) on the second input, measures the share of the
        visible curve length with opposite flows on its two sides (the
        information properties OppositeShare, AlignedShare,
        UnadjustedOppositeShare, VisibleCurveLength). The camera is not
        followed live: set the properties again after moving it (the RAP
        Surface representation's RAPFlowAdjust follows the view by itself).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>RAP Orient's surface.</Documentation>
      </InputProperty>
      <InputProperty name="Curves" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>RAP Orient's curve edges (output 2), for the measure.</Documentation>
      </InputProperty>
      <IntVectorProperty name="UseCamera" command="SetUseCamera" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Judge the view through the camera below; off changes nothing.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CameraPosition" command="SetCameraPosition"
                            number_of_elements="3" default_values="0 0 1"/>
      <DoubleVectorProperty name="CameraFocalPoint" command="SetCameraFocalPoint"
                            number_of_elements="3" default_values="0 0 0"/>
      <DoubleVectorProperty name="CameraViewUp" command="SetCameraViewUp"
                            number_of_elements="3" default_values="0 1 0"/>
      <DoubleVectorProperty name="CameraViewAngle" command="SetCameraViewAngle"
                            number_of_elements="1" default_values="30"/>
      <IntVectorProperty name="CameraParallelProjection" command="SetCameraParallelProjection"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="CameraParallelScale" command="SetCameraParallelScale"
                            number_of_elements="1" default_values="1"/>
      <IntVectorProperty name="ImageSize" command="SetImageSize" number_of_elements="2"
                         default_values="1000 1000">
        <IntRangeDomain name="range" min="1 1"/>
        <Documentation>Size in pixels of the picture judged (the view's size).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Symmetry" command="SetSymmetry" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Vector field"/>
          <Entry value="2" text="Line field"/>
          <Entry value="4" text="Cross field"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="Adjust" command="SetAdjust" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Turn regions; off only measures.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Alpha" command="SetAlpha" number_of_elements="1"
                            default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Weight of the boundary term (Eq. 2).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Beta" command="SetBeta" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Weight of the area term (Eq. 2).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CollapseThreshold" command="SetCollapseThreshold"
                            number_of_elements="1" default_values="0.02" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SideOffset" command="SetSideOffset"
                            number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.5" max="100"/>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumBufferSize" command="SetMaximumBufferSize"
                         number_of_elements="1" default_values="1024" panel_visibility="advanced">
        <IntRangeDomain name="range" min="16" max="16384"/>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfDirections" command="SetNumberOfDirections"
                         number_of_elements="1" default_values="36" panel_visibility="advanced">
        <IntRangeDomain name="range" min="2" max="360"/>
      </IntVectorProperty>
      <!-- What the last run measured (rank 0's, which runs on the whole surface). -->
      <DoubleVectorProperty name="OppositeShare" command="GetOppositeShare" information_only="1"
                            number_of_elements="1" default_values="0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Share of the visible curve length with opposite flows (over 120 degrees apart), after the adjustment.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AlignedShare" command="GetAlignedShare" information_only="1"
                            number_of_elements="1" default_values="0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Share of the visible curve length with aligned flows (under 60 degrees apart).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="UnadjustedOppositeShare" command="GetUnadjustedOppositeShare" information_only="1"
                            number_of_elements="1" default_values="0">
        <SimpleDoubleInformationHelper/>
        <Documentation>The opposite share without the adjustment.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="VisibleCurveLength" command="GetVisibleCurveLength" information_only="1"
                            number_of_elements="1" default_values="0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Visible curve length measured, pixels (0: nothing measured).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfReversedRegions" command="GetNumberOfReversedRegions"
                         information_only="1" number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>Regions the adjustment turned.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Surface" index="0"/>
      <OutputPort name="Measured Curves" index="1"/>
      <Hints>
        <ShowInMenu category="RAP"/>
        <RepresentationType view="RenderView" type="RAP Surface" port="0"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
