<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ScaledJacobian" class="vtkScaledJacobian" label="Scaled Jacobian">
      <Documentation
        short_help="Scaled Jacobian and certified validity of B-spline solids."
        long_help="Converts B-spline solids to exact Bézier hexahedra coloured by the scaled Jacobian and computes the quality statistics.">
        Input: B-spline solids (a multiblock of control nets, or one control net, with field
        arrays Degrees, KnotsU/V/W, PatchId). Output 0: the solids as exact Bézier hexahedra
        (VTK_BEZIER_HEXAHEDRON) sharing their nodes, so Extract Surface gives the outer boundary,
        with point data ScaledJacobian (det J / (|H_u| |H_v| |H_w|) at every Bézier node, the
        least of the cells meeting there), cell data PatchId, MinScaledJacobian (each element's
        least scaled Jacobian: Threshold it to find the worst elements) and Certified (1 where
        det J &gt; 0 is proven on the element), and the statistics as field data. Output 1: a
        one-row table of MinScaledJacobian (the least value found, attained),
        MinScaledJacobianLower (a certified bound, at most QualityOptions::scaledJacobianGap
        below it), where it is
        (MinScaledJacobianPatch, MinScaledJacobianElement: element index per direction,
        MinScaledJacobianAt: the patch's parameters), AvgScaledJacobian (volume-weighted),
        LowSJVolumeRatio (share of volume with 0 &lt; scaled Jacobian &lt;= 0.2, by quadrature), Volume,
        CertifiedPositive (det J &gt; 0 proven on every Bézier element), Elements,
        UncertifiedElements, NegativeElements and ScaledJacobianHistogram (the shares of the
        volume with scaled Jacobian in 40 bins of width 0.05 from -1 to 1, by quadrature). Output 2: the knot lines of the solids (the
        edges of their Bézier elements, each once per solid) as polylines evaluated exactly at
        KnotLinePoints points per element edge, with cell data PatchId, Direction (0, 1, 2 for
        u, v, w) and BezierCells (the ids of the output 0 cells sharing the edge, -1 for none).
        Output 3 (Curved Surface): the outer boundary of output 0, each Bézier face tessellated
        SurfaceSubdivision times, coloured by ScaledJacobian: the curved solids, shown on Apply
        (output 0 is shown as its outline; raise its Nonlinear Subdivision Level to see it curved).
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkMultiBlockDataSet" />
          <DataType value="vtkStructuredGrid" />
        </DataTypeDomain>
        <Documentation>
          B-spline solids: control nets as vtkStructuredGrid with field data Degrees, KnotsU,
          KnotsV, KnotsW and PatchId, alone or as the blocks of a multiblock dataset.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="MaxSubdivision" command="SetMaxSubdivision"
        number_of_elements="1" default_values="6" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="12" />
        <Documentation>
          How many times a Bézier element may be split (de Casteljau) while proving that
          det J &gt; 0 on it from the Bernstein coefficients of det J. Elements still
          unproven at this depth are counted as UncertifiedElements.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GaussPoints" command="SetGaussPoints"
        number_of_elements="1" default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="10" />
        <Documentation>
          Gauss–Legendre points per parameter direction and Bézier element used to integrate
          the volume, the volume-weighted average scaled Jacobian and the low-quality volume
          share; they are also sample points of the minimum scaled Jacobian.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="KnotLinePoints" command="SetKnotLinePoints"
        number_of_elements="1" default_values="16" panel_visibility="advanced">
        <IntRangeDomain name="range" min="2" max="64" />
        <Documentation>
          Points per element edge of the knot lines (output Knot Lines), evaluated exactly on
          the solids: more points draw curved edges smoother.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SurfaceSubdivision" command="SetSurfaceSubdivision"
        number_of_elements="1" default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="6" />
        <Documentation>
          How many times each outer Bézier face of output Curved Surface is subdivided (as the
          display's Nonlinear Subdivision Level): more draws the curved solids finer.
        </Documentation>
      </IntVectorProperty>

      <OutputPort name="Bezier Hexahedra" index="0" />
      <OutputPort name="Statistics" index="1" />
      <OutputPort name="Knot Lines" index="2" />
      <OutputPort name="Curved Surface" index="3" />
      <Hints>
        <ShowInMenu category="Trivariate Splines: All Filters" />
        <!-- Point data ScaledJacobian is the active scalars, so ParaView colours by it on
             Apply. No proxy hint sets a display's Nonlinear Subdivision Level, which output 0
             needs at 2 or more to be drawn curved: output 3 is the curved surface, shown as a
             surface, and output 0 as its outline. -->
        <RepresentationType view="RenderView" type="Outline" port="0" />
        <RepresentationType view="RenderView" type="Surface" port="3" />
        <View type="SpreadSheetView" port="1" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
