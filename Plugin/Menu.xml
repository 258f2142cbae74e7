<ServerManagerConfiguration>
  <!-- The menu a user follows: the chain's stages in the order they run, numbered (ParaView
       sorts a category's entries by label) and in plain words. Each entry is its stage filter
       itself (its class; its base proxy's properties and defaults) under a label of its
       own: paraview.simple names its functions after the labels, so the stage filters keep
       theirs, the pvpython names of the contract, and stay listed under "Trivariate Splines:
       All Filters". Hints are not inherited: each entry states its stage's. -->
  <ProxyGroup name="filters">
    <SourceProxy name="Step1TetMesh" label="1 Tet Mesh from a Closed Surface"
      class="vtkTetGenMesh" base_proxygroup="filters" base_proxyname="TetGenMesh">
      <Documentation short_help="Step 1 (skip it for a tet mesh): a closed surface filled with tetrahedra by TetGen, as TetGenMesh.">
        Step 1 of the chain, TetGenMesh: a closed surface (.stl, .ply, .obj, ...) repaired and
        filled with tetrahedra by TetGen. Skip it when the input is a tet mesh already. Next:
        2 Split into Seven Blocks.
      </Documentation>
      <Hints>
        <ShowInMenu category="Trivariate Splines" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="Step2Partition" label="2 Split into Seven Blocks"
      class="vtkPillowPartition" base_proxygroup="filters" base_proxyname="PillowPartition">
      <Documentation short_help="Step 2: the boundary in six patches, the cube map and the pillow cut into seven sub-volumes, as PillowPartition.">
        Step 2 of the chain, PillowPartition: the boundary segmented into six patches, the
        tet mesh mapped onto a cube and cut into seven sub-volumes by the pillow operation.
        Next: 3 Fit the Block Edges.
      </Documentation>
      <Hints>
        <ShowInMenu category="Trivariate Splines" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="Step3Edges" label="3 Fit the Block Edges"
      class="vtkCurveFit" base_proxygroup="filters" base_proxyname="CurveFit">
      <Documentation short_help="Step 3: the initial solids and the 32 block edges fitted as B-spline curves, as CurveFit.">
        Step 3 of the chain, CurveFit: the initial solids of the seven blocks and their 32
        edges fitted as B-spline curves, validity kept. Next: 4 Fit the Block Faces.
      </Documentation>
      <Hints>
        <ShowInMenu category="Trivariate Splines" />
        <RepresentationType view="RenderView" type="Surface With Edges" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="Step4Faces" label="4 Fit the Block Faces"
      class="vtkSurfaceFit" base_proxygroup="filters" base_proxyname="SurfaceFit">
      <Documentation short_help="Step 4: the 24 block faces fitted as B-spline surfaces, edges fixed, as SurfaceFit.">
        Step 4 of the chain, SurfaceFit: the 24 block faces fitted as B-spline surfaces, their
        edges fixed, validity kept. Next: 5 Fit the Solids.
      </Documentation>
      <Hints>
        <ShowInMenu category="Trivariate Splines" />
        <RepresentationType view="RenderView" type="Surface With Edges" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="Step5Solids" label="5 Fit the Solids"
      class="vtkTBSFit" base_proxygroup="filters" base_proxyname="TBSFit">
      <Documentation short_help="Step 5: the seven trivariate B-spline solids fitted to their sub-volumes, faces fixed, as TBSFit.">
        Step 5 of the chain, TBSFit: the seven trivariate B-spline solids fitted to the inner
        vertices of their sub-volumes, their faces fixed, validity kept. Next: 6 Smooth the
        Solids.
      </Documentation>
      <Hints>
        <ShowInMenu category="Trivariate Splines" />
        <RepresentationType view="RenderView" type="Surface With Edges" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="Step6Smooth" label="6 Smooth the Solids"
      class="vtkSmoothFair" base_proxygroup="filters" base_proxyname="SmoothFair">
      <Documentation short_help="Step 6: smoothness across the solids, fairness and scaled Jacobian raised, validity kept, as SmoothFair.">
        Step 6 of the chain, SmoothFair: the solids made smoother across their interfaces and
        fairer, then their scaled Jacobian raised, validity kept. Save the result with File ▸
        Save Data (G+Smo XML). Next: 7 Check the Quality.
      </Documentation>
      <Hints>
        <ShowInMenu category="Trivariate Splines" />
        <RepresentationType view="RenderView" type="Surface With Edges" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="Step7Quality" label="7 Check the Quality (Scaled Jacobian)"
      class="vtkScaledJacobian" base_proxygroup="filters" base_proxyname="ScaledJacobian">
      <Documentation short_help="Step 7: the solids as exact Bézier hexahedra coloured by scaled Jacobian, det J &gt; 0 certified, as ScaledJacobian.">
        Step 7 of the chain, ScaledJacobian: the solids as exact Bézier hexahedra coloured by
        their scaled Jacobian, the certificate of det J &gt; 0 on every element and the
        statistics (output Statistics). Threshold the cell data MinScaledJacobian to find the
        worst elements.
      </Documentation>
      <Hints>
        <ShowInMenu category="Trivariate Splines" />
        <RepresentationType view="RenderView" type="Outline" port="0" />
        <RepresentationType view="RenderView" type="Surface" port="3" />
        <View type="SpreadSheetView" port="1" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
