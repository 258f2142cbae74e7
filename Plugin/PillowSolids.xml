<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- The whole chain in one step: the stage filters themselves as subproxies (their own
         defaults, run's), the key options exposed. -->
    <SourceProxy name="PillowSolids" class="vtkPillowSolids" label="B-spline Solids from Tet Mesh">
      <Documentation
        short_help="The whole chain in one step: a tet mesh in, certified B-spline solids out, as pillow run fits them."
        long_help="Partition, curves, faces, solids and smoothing in one filter, with pillow run's defaults.">
        One step from a tet mesh to the smoothed B-spline solids: the chain's own filters
        (Pillow Start: the partition with its retries and the block edges; Surface Fit; TBS Fit;
        Smooth Fair) run inside it with their defaults, those of `pillow run`. Grid, degree and
        the segmentation are set here; the other settings are the stage filters'. Output: the
        Solids (seven control nets) and the Partition, as Smooth Fair's: connect 7 Check the
        Quality (Scaled Jacobian) to see them, or save them as G+Smo XML. For a closed surface,
        run 1 Tet Mesh from a Closed Surface first. A stage that fails reports one error.
      </Documentation>

      <SubProxy command="SetStartStage">
        <Proxy name="Start" proxygroup="filters" proxyname="PillowStart" />
        <ExposedProperties>
          <Property name="Grid" />
          <Property name="Degree" />
          <Property name="SegmentationMethod" />
          <Property name="RelocateCorners" />
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetSurfacesStage">
        <Proxy name="Surfaces" proxygroup="filters" proxyname="SurfaceFit" />
      </SubProxy>
      <SubProxy command="SetSolidsStage">
        <Proxy name="Solids" proxygroup="filters" proxyname="TBSFit" />
      </SubProxy>
      <SubProxy command="SetSmoothStage">
        <Proxy name="Smooth" proxygroup="filters" proxyname="SmoothFair" />
        <ExposedProperties>
          <Property name="JacobianTarget" />
        </ExposedProperties>
      </SubProxy>

      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <Documentation>
          A tet mesh of one genus-0 solid (only VTK_TETRA cells), e.g. the output of TetGenMesh.
        </Documentation>
      </InputProperty>
      <InputProperty name="Patches" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          Optional: the six boundary patches (cell array PatchId 0..5), as PillowPartition's
          Patches, e.g. TetGenMesh's Boundary output. Without it the boundary is segmented
          automatically.
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>

      <Hints>
        <ShowInMenu category="Trivariate Splines" />
        <RepresentationType view="RenderView" type="Surface With Edges" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
