<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- PillowPartition's properties, inputs and outputs (base proxy), and CurveFit's settings
         from a CurveFit of its own (the subproxy the filter runs on each partition). -->
    <SourceProxy name="PillowStart" class="vtkPillowStart" label="Pillow Start"
      base_proxygroup="filters" base_proxyname="PillowPartition">
      <Documentation
        short_help="PillowPartition and CurveFit in one, the partition tried again where the curves cannot start on it (as pillow run)."
        long_help="The fitting chain's start: the pillow partition (as PillowPartition) and the curves stage on it (as CurveFit), retrying the partition where the curves stage fails.">
        Partitions the mesh as PillowPartition does and runs the curves stage (initial solids and
        the 32 block curves, as CurveFit) on the partition. Where that stage fails (no valid
        initial solids), the partition recipe's next attempt is tried: the first segmentation
        where the chosen one was another (a warning says so), then the corners as labelled
        where they were relocated. Outputs 0-2: PillowPartition's, for the partition kept;
        output 3: the curves stage's (Solids and Partition), to connect SurfaceFit to. One
        error line names the part that failed for every attempt.
      </Documentation>

      <SubProxy command="SetCurvesStage">
        <Proxy name="Curves" proxygroup="filters" proxyname="CurveFit" />
        <ExposedProperties>
          <Property name="Grid" />
          <Property name="Degree" />
          <Property name="KnotUniformShare" />
          <Property name="LambdaC" />
          <Property name="ParameterCorrection" />
          <Property name="CorrectionReach" />
          <Property name="Validity" />
          <Property name="MaxIterations" />
          <Property name="WeightSearch" />
        </ExposedProperties>
      </SubProxy>

      <IntVectorProperty name="FitCurves" command="SetFitCurves"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Run the curves stage on each partition and retry the partition where it fails. Off:
          the partition only (output 3 empty), retried only where the partition itself fails.
        </Documentation>
      </IntVectorProperty>

      <OutputPort name="Blocks" index="0" />
      <OutputPort name="Parameterized Mesh" index="1" />
      <OutputPort name="Patches" index="2" />
      <OutputPort name="Curves" index="3" />
      <Hints>
        <ShowInMenu category="Trivariate Splines" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
