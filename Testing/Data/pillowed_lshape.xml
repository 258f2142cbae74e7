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
1 0.33333333333333331 0.33333333333333331
0.33333333333333331 1 0.33333333333333331
0.83333333333333337 0.83333333333333337 0.33333333333333331
0.33333333333333331 0.33333333333333331 0.66666666666666674
1 0.33333333333333331 0.66666666666666674
0.33333333333333331 1 0.66666666666666674
0.83333333333333337 0.83333333333333337 0.66666666666666674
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
1 0.33333333333333331 0.33333333333333331
1.6666666666666667 0.33333333333333331 0.33333333333333331
0.83333333333333337 0.83333333333333337 0.33333333333333331
1.6666666666666667 0.66666666666666674 0.33333333333333331
1 0.33333333333333331 0.66666666666666674
1.6666666666666667 0.33333333333333331 0.66666666666666674
0.83333333333333337 0.83333333333333337 0.66666666666666674
1.6666666666666667 0.66666666666666674 0.66666666666666674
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
0.33333333333333331 1 0.33333333333333331
0.83333333333333337 0.83333333333333337 0.33333333333333331
0.33333333333333331 1.6666666666666667 0.33333333333333331
0.66666666666666674 1.6666666666666667 0.33333333333333331
0.33333333333333331 1 0.66666666666666674
0.83333333333333337 0.83333333333333337 0.66666666666666674
0.33333333333333331 1.6666666666666667 0.66666666666666674
0.66666666666666674 1.6666666666666667 0.66666666666666674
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
0 1 0
0 0 1
0 1 1
0.33333333333333331 0.33333333333333331 0.33333333333333331
0.33333333333333331 1 0.33333333333333331
0.33333333333333331 0.33333333333333331 0.66666666666666674
0.33333333333333331 1 0.66666666666666674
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
0 0 0
0 0 1
1 0 0
1 0 1
0.33333333333333331 0.33333333333333331 0.33333333333333331
0.33333333333333331 0.33333333333333331 0.66666666666666674
1 0.33333333333333331 0.33333333333333331
1 0.33333333333333331 0.66666666666666674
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
1 0.33333333333333331 0.33333333333333331
0.33333333333333331 1 0.33333333333333331
0.83333333333333337 0.83333333333333337 0.33333333333333331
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
0.33333333333333331 0.33333333333333331 0.66666666666666674
0.33333333333333331 1 0.66666666666666674
1 0.33333333333333331 0.66666666666666674
0.83333333333333337 0.83333333333333337 0.66666666666666674
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="7">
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
2 0 0
2 0 1
2 1 0
2 1 1
1.6666666666666667 0.33333333333333331 0.33333333333333331
1.6666666666666667 0.33333333333333331 0.66666666666666674
1.6666666666666667 0.66666666666666674 0.33333333333333331
1.6666666666666667 0.66666666666666674 0.66666666666666674
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="8">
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
2 0 0
2 0 1
1 0.33333333333333331 0.33333333333333331
1 0.33333333333333331 0.66666666666666674
1.6666666666666667 0.33333333333333331 0.33333333333333331
1.6666666666666667 0.33333333333333331 0.66666666666666674
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="9">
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
1 1 0
2 1 0
1 1 1
2 1 1
0.83333333333333337 0.83333333333333337 0.33333333333333331
1.6666666666666667 0.66666666666666674 0.33333333333333331
0.83333333333333337 0.83333333333333337 0.66666666666666674
1.6666666666666667 0.66666666666666674 0.66666666666666674
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="10">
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
2 0 0
1 1 0
2 1 0
1 0.33333333333333331 0.33333333333333331
1.6666666666666667 0.33333333333333331 0.33333333333333331
0.83333333333333337 0.83333333333333337 0.33333333333333331
1.6666666666666667 0.66666666666666674 0.33333333333333331
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="11">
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
1 0 1
1 1 1
2 0 1
2 1 1
1 0.33333333333333331 0.66666666666666674
0.83333333333333337 0.83333333333333337 0.66666666666666674
1.6666666666666667 0.33333333333333331 0.66666666666666674
1.6666666666666667 0.66666666666666674 0.66666666666666674
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="12">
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
0 2 0
0 1 1
0 2 1
0.33333333333333331 1 0.33333333333333331
0.33333333333333331 1.6666666666666667 0.33333333333333331
0.33333333333333331 1 0.66666666666666674
0.33333333333333331 1.6666666666666667 0.66666666666666674
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="13">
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
1 1 0
1 1 1
1 2 0
1 2 1
0.83333333333333337 0.83333333333333337 0.33333333333333331
0.83333333333333337 0.83333333333333337 0.66666666666666674
0.66666666666666674 1.6666666666666667 0.33333333333333331
0.66666666666666674 1.6666666666666667 0.66666666666666674
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="14">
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
0 2 0
1 2 0
0 2 1
1 2 1
0.33333333333333331 1.6666666666666667 0.33333333333333331
0.66666666666666674 1.6666666666666667 0.33333333333333331
0.33333333333333331 1.6666666666666667 0.66666666666666674
0.66666666666666674 1.6666666666666667 0.66666666666666674
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="15">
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
0 2 0
1 2 0
0.33333333333333331 1 0.33333333333333331
0.83333333333333337 0.83333333333333337 0.33333333333333331
0.33333333333333331 1.6666666666666667 0.33333333333333331
0.66666666666666674 1.6666666666666667 0.33333333333333331
  </coefs>
 </Geometry>
 <Geometry type="TensorBSpline3" id="16">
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
0 1 1
0 2 1
1 1 1
1 2 1
0.33333333333333331 1 0.66666666666666674
0.33333333333333331 1.6666666666666667 0.66666666666666674
0.83333333333333337 0.83333333333333337 0.66666666666666674
0.66666666666666674 1.6666666666666667 0.66666666666666674
  </coefs>
 </Geometry>
 <MultiPatch parDim="3" id="17">
  <patches type="id_range">0 16</patches>
  <interfaces>
0 1 3 6 2 0 1 0 1 1
0 2 1 1 0 1 2 0 1 1
0 3 4 6 1 2 0 1 0 1
0 4 2 3 0 1 2 1 0 1
0 5 5 6 0 1 2 1 1 0
0 6 6 6 1 0 2 1 1 1
1 2 7 6 2 1 0 1 1 1
1 3 8 6 1 2 0 1 0 1
1 4 9 6 0 2 1 1 1 1
1 5 10 6 0 1 2 1 1 0
1 6 11 6 1 0 2 1 1 1
2 1 12 6 2 0 1 0 1 1
2 2 13 6 2 1 0 1 1 1
2 4 14 6 0 2 1 1 1 1
2 5 15 6 0 1 2 1 1 0
2 6 16 6 1 0 2 1 1 1
3 1 4 3 1 0 2 1 1 1
3 2 12 1 0 1 2 0 1 1
3 3 5 1 1 0 2 1 1 1
3 4 6 3 0 1 2 1 0 1
4 1 5 3 1 0 2 1 1 1
4 2 6 1 0 1 2 0 1 1
4 4 8 3 0 1 2 1 0 1
5 2 10 1 0 1 2 0 1 1
5 4 15 3 0 1 2 1 0 1
6 2 16 1 0 1 2 0 1 1
6 4 11 3 0 1 2 1 0 1
7 1 10 2 0 1 2 0 1 1
7 2 11 4 1 0 2 1 1 1
7 3 8 4 0 1 2 1 0 1
7 4 9 2 1 0 2 1 1 1
8 1 10 3 1 0 2 1 1 1
8 2 11 1 0 1 2 0 1 1
9 1 13 3 1 0 2 1 1 1
9 3 10 4 0 1 2 1 0 1
9 4 11 2 1 0 2 1 1 1
12 2 14 1 0 1 2 0 1 1
12 3 15 1 1 0 2 1 1 1
12 4 16 3 0 1 2 1 0 1
13 1 15 2 0 1 2 0 1 1
13 2 16 4 1 0 2 1 1 1
13 4 14 2 1 0 2 1 1 1
14 3 15 4 0 1 2 1 0 1
14 4 16 2 1 0 2 1 1 1
  </interfaces>
  <boundary>
3 5
4 5
5 5
6 5
7 5
8 5
9 5
10 5
11 5
12 5
13 5
14 5
15 5
16 5
  </boundary>
 </MultiPatch>
</xml>
