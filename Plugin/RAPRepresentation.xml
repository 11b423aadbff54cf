<ServerManagerConfiguration>
  <!-- "RAP Surface": ParaView's Surface representation drawn with
       vtkRAPMapper (vtkRAPSurfaceRepresentation). It shares every property
       of the Surface representation and adds the RAP ones. -->
  <ProxyGroup name="representations">
    <RepresentationProxy name="RAPSurfaceRepresentation"
                         class="vtkRAPSurfaceRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="SurfaceRepresentation">
      <Documentation>
        A surface with RAP tiles along its field (the arrays of RAP Orient or
        RAP Flow Adjust), drawn by vtkRAPMapper.
      </Documentation>
      <IntVectorProperty name="RAPPattern" command="SetPatternType"
                         number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Circle"/>
          <Entry value="1" text="Quad"/>
          <Entry value="2" text="Nested quad"/>
          <Entry value="3" text="Diamond"/>
        </EnumerationDomain>
        <Documentation>Shape of the RAP element.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RAPScreenSize" command="SetRAPScreenSize"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="4096"/>
        <Documentation>Smallest on-screen tile size in pixels: tiles stay between it and twice it as the camera zooms (nested levels). 0: object-space tiles.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RAPPatternScale" command="SetPatternScale"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-6" max="1e6"/>
        <Documentation>Tiles per unit of the RAP coordinates.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RAPShading" command="SetShadingMode"
                         number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="Phong"/>
          <Entry value="2" text="Gooch"/>
        </EnumerationDomain>
        <Documentation>None: the bands' colours; Phong: scaled by the headlight, band order kept; Gooch: CIELAB warm/cool, every band keeps its lightness.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RAPShadingFloor" command="SetShadingFloor"
                            number_of_elements="1" default_values="0.55">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Darkest Phong factor.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RAPGoochAngle" command="SetGoochAngle"
                            number_of_elements="1" default_values="35">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Largest chroma turn of the light band in Gooch shading, degrees.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RAPNeutralColor" command="SetNeutralColor"
                            number_of_elements="3" default_values="0.5 0.5 0.5">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>Colour of cells without a pattern.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RAPFlowAdjust" command="SetFlowAdjust"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Flow adjustment follows the view: when the camera or the view size changed, vtkFlowAdjust turns the regions of RAP Orient's output for the view before it is drawn (only the adjustment runs again, not RAP Orient).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RAPFlowSymmetry" command="SetFlowSymmetry"
                         number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Vector field"/>
          <Entry value="2" text="Line field"/>
          <Entry value="4" text="Cross field"/>
        </EnumerationDomain>
        <Documentation>The field's symmetry for the flow adjustment (as RAP Orient's): a line field's regions may reverse, a cross field's turn by quarter turns, a vector field's keep their signs.</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <Extension name="GeometryRepresentation">
      <Documentation>Adds "RAP Surface" to the representations of polygonal data.</Documentation>
      <RepresentationType subproxy="RAPSurfaceRepresentation" text="RAP Surface" subtype="Surface"/>
      <SubProxy>
        <Proxy name="RAPSurfaceRepresentation" proxygroup="representations"
               proxyname="RAPSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
        </ShareProperties>
        <ExposedProperties>
          <Property name="RAPPattern"/>
          <Property name="RAPScreenSize"/>
          <Property name="RAPPatternScale"/>
          <Property name="RAPShading"/>
          <Property name="RAPShadingFloor"/>
          <Property name="RAPGoochAngle"/>
          <Property name="RAPNeutralColor"/>
          <Property name="RAPFlowAdjust"/>
          <Property name="RAPFlowSymmetry"/>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
