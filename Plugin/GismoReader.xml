<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- ParaView 5.11's reader factory offers a file to its readers in the order of their
         names (OpenDataFile takes the first that claims it, the GUI preselects it), it has no
         priority between readers, and its CityGML reader claims every .xml (no CanReadFile):
         this name comes before "CityGML Reader", and CanReadFile claims G+Smo solids only. -->
    <SourceProxy name="BSplineSolidsReader" class="vtkGismoReader" label="G+Smo XML Reader">
      <Documentation
        short_help="Reads multi-patch B-spline solids from G+Smo XML."
        long_help="Reads the TensorBSpline3 geometries of a G+Smo XML file as control nets.">
        Reads a G+Smo XML file (&lt;Geometry type="TensorBSpline3"&gt; patches and an optional
        &lt;MultiPatch parDim="3"&gt; listing them by id_range or id_index). The output is a
        multiblock dataset with one block per patch, in the order of the multipatch: the
        control net as a structured grid with field data Degrees, KnotsU, KnotsV, KnotsW and
        PatchId, the input of the ScaledJacobian filter and of the G+Smo writer. Wrong
        coefficient counts, non-clamped or decreasing knots, NaN or infinite numbers, unknown
        geometry types and malformed or truncated XML are reported with the file and line.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>
          The G+Smo XML file with the B-spline solids.
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="xml" file_description="G+Smo XML B-spline solids" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
