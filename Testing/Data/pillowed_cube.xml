<?xml version="1.0" encoding="UTF-8"?>
<xml>
 <Geometry type="TensorBSpline3" id="0">
  <Basis type="TensorBSplineBasis3">
   <Basis type="BSplineBasis" index="0">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="1">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="2">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
  </Basis>
  <coefs geoDim="3">
0.33333333333333331 0.33333333333333331 0.33333333333333331
0.66666666666666663 0.33333333333333331 0.33333333333333331
0.33333333333333331 0.66666666666666663 0.33333333333333331
0.66666666666666663 0.66666666666666663 0.33333333333333331
0.33333333333333331 0.33333333333333331 0.66666666666666663
0.66666666666666663 0.33333333333333331 0.66666666666666663
0.33333333333333331 0.66666666666666663 0.66666666666666663
0.66666666666666663 0.66666666666666663 0.66666666666666663
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="1">
  <Basis type="TensorBSplineBasis3">
   <Basis type="BSplineBasis" index="0">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="1">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="2">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
  </Basis>
  <coefs geoDim="3">
0 0 0
0 1 0
0 0 1
0 1 1
0.33333333333333331 0.33333333333333331 0.33333333333333331
0.33333333333333331 0.66666666666666663 0.33333333333333331
0.33333333333333331 0.33333333333333331 0.66666666666666663
0.33333333333333331 0.66666666666666663 0.66666666666666663
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="2">
  <Basis type="TensorBSplineBasis3">
   <Basis type="BSplineBasis" index="0">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="1">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="2">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
  </Basis>
  <coefs geoDim="3">
1 0 0
1 0 1
1 1 0
1 1 1
0.66666666666666663 0.33333333333333331 0.33333333333333331
0.66666666666666663 0.33333333333333331 0.66666666666666663
0.66666666666666663 0.66666666666666663 0.33333333333333331
0.66666666666666663 0.66666666666666663 0.66666666666666663
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="3">
  <Basis type="TensorBSplineBasis3">
   <Basis type="BSplineBasis" index="0">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="1">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="2">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
  </Basis>
  <coefs geoDim="3">
0 0 0
0 0 1
1 0 0
1 0 1
0.33333333333333331 0.33333333333333331 0.33333333333333331
0.33333333333333331 0.33333333333333331 0.66666666666666663
0.66666666666666663 0.33333333333333331 0.33333333333333331
0.66666666666666663 0.33333333333333331 0.66666666666666663
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="4">
  <Basis type="TensorBSplineBasis3">
   <Basis type="BSplineBasis" index="0">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="1">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="2">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
  </Basis>
  <coefs geoDim="3">
0 1 0
1 1 0
0 1 1
1 1 1
0.33333333333333331 0.66666666666666663 0.33333333333333331
0.66666666666666663 0.66666666666666663 0.33333333333333331
0.33333333333333331 0.66666666666666663 0.66666666666666663
0.66666666666666663 0.66666666666666663 0.66666666666666663
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="5">
  <Basis type="TensorBSplineBasis3">
   <Basis type="BSplineBasis" index="0">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="1">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="2">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
  </Basis>
  <coefs geoDim="3">
0 0 0
1 0 0
0 1 0
1 1 0
0.33333333333333331 0.33333333333333331 0.33333333333333331
0.66666666666666663 0.33333333333333331 0.33333333333333331
0.33333333333333331 0.66666666666666663 0.33333333333333331
0.66666666666666663 0.66666666666666663 0.33333333333333331
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="6">
  <Basis type="TensorBSplineBasis3">
   <Basis type="BSplineBasis" index="0">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="1">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
   <Basis type="BSplineBasis" index="2">
    <KnotVector degree="1">0 0 1 1</KnotVector>
   </Basis>
  </Basis>
  <coefs geoDim="3">
0 0 1
0 1 1
1 0 1
1 1 1
0.33333333333333331 0.33333333333333331 0.66666666666666663
0.33333333333333331 0.66666666666666663 0.66666666666666663
0.66666666666666663 0.33333333333333331 0.66666666666666663
0.66666666666666663 0.66666666666666663 0.66666666666666663
  </coefs>
 </Geometry>
 <MultiPatch parDim="3" id="7">
  <patches type="id_range">0 6</patches>
  <interfaces>
0 1 1 6 2 0 1 0 1 1
0 2 2 6 2 1 0 1 1 1
0 3 3 6 1 2 0 1 0 1
0 4 4 6 0 2 1 1 1 1
0 5 5 6 0 1 2 1 1 0
0 6 6 6 1 0 2 1 1 1
1 1 3 3 1 0 2 1 1 1
1 2 4 1 0 1 2 0 1 1
1 3 5 1 1 0 2 1 1 1
1 4 6 3 0 1 2 1 0 1
2 1 5 2 0 1 2 0 1 1
2 2 6 4 1 0 2 1 1 1
2 3 3 4 0 1 2 1 0 1
2 4 4 2 1 0 2 1 1 1
3 1 5 3 1 0 2 1 1 1
3 2 6 1 0 1 2 0 1 1
4 3 5 4 0 1 2 1 0 1
4 4 6 2 1 0 2 1 1 1
  </interfaces>
  <boundary>
1 5
2 5
3 5
4 5
5 5
6 5
  </boundary>
 </MultiPatch>
</xml>
