<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="WheelRailWear" instantiationToken="{ce102b0e-3439-3534-af88-8049c949b4a2}" description="Wheel-rail contact and wheel wear of one railway wheelset: kinematics in, contact forces and wear of both wheels out (SI units, track frame x forward, y left, z up)" author="WheelRailWear developers" version="0.1.0" license="Apache-2.0" generationTool="wheel_rail_wear 0.1.0 (src/fmi3/description.rs)" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="WheelRailWear" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="false" providesPerElementDependencies="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="WheelRailWear" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="ContactModel">
      <Item name="Hertz" value="1" description="Hertz ellipse per contact point (exact elliptic integrals), FASTSIM on the ellipse"/>
      <Item name="KP" value="2" description="Kik-Piotrowski: non-elliptic patch from the virtual penetration kpEpsilon of the undeformed gap, semi-elliptic pressure per strip, p0 from compatibility"/>
      <Item name="RNHM" value="3" description="RNHM (Sun et al. 2023): KP with the patch-averaged contact angle, a geometry-dependent reduction factor and an equivalent ellipse for the creep coefficients"/>
    </EnumerationType>
    <EnumerationType name="RigidSlip">
      <Item name="plane" value="1" description="on the tangent plane at the initial contact point (seed Eq. 4)"/>
      <Item name="curved" value="2" description="on the curved mean contact surface: the longitudinal rigid slip gains omega*cos(delta)*dz/V (seed Eqs. 5-6)"/>
      <Item name="curvedWheel" value="3" description="on the curved undeformed wheel surface (Kalker&apos;s rigid slip of the undeformed particles, CONTACT&apos;s true surfaces): dz of the wheel instead of the mean surface"/>
    </EnumerationType>
    <EnumerationType name="TangentialModel">
      <Item name="strip" value="1" description="strip theory in closed form on the patch&apos;s strips (adhesion and slip zones, tractions, slip and frictional work without discretisation along the rolling direction), calibrated to Kalker&apos;s C11, C22, C23, C33; FASTSIM blended in where spin-driven sliding leaves its domain"/>
      <Item name="FASTSIM" value="2" description="Kalker&apos;s FASTSIM on the strips x elements grid"/>
    </EnumerationType>
    <EnumerationType name="NormalMode">
      <Item name="penetration" value="1" description="forces from the pose: each patch carries the force of its interpenetration (the dynamics loop)"/>
      <Item name="prescribedLoad" value="2" description="quasi-static: the rigid wheelset&apos;s z and roll are solved so that each wheel&apos;s vertical force equals load.left / load.right (ws.z, ws.roll ignored; the last solution starts the next solve)"/>
      <Item name="prescribedLoadPerWheel" value="3" description="quasi-static, per wheel: ws.y, ws.roll and ws.yaw are given; each wheel is placed where it just touches its rail and pressed down vertically from there until it carries its load (the Manchester benchmark&apos;s set-up); ws.z does not enter, solved.z is the mean of the two wheels&apos; heights"/>
    </EnumerationType>
    <EnumerationType name="OmegaMode">
      <Item name="input" value="1" description="ω from the input ws.omega"/>
      <Item name="freeRolling" value="2" description="ω solved so that the creep forces give no torque about the axle (no traction, no braking)"/>
    </EnumerationType>
    <EnumerationType name="TractionBound">
      <Item name="elliptic" value="1" description="μ times the Hertz pressure 3N/(2πab)·√(1 − x²/a² − y²/b²)"/>
      <Item name="parabolic" value="2" description="μ times FASTSIM&apos;s classic parabolic pressure 2N/(πab)·(1 − x²/a² − y²/b²)"/>
    </EnumerationType>
    <EnumerationType name="WearLaw">
      <Item name="Yang" value="1" description="Yang et al. 2017 (Chinese high-speed wheel steel): k = 3.57·pγ (pγ &lt; 5), 17.9 (5 ≤ pγ ≤ 20), 12.3·pγ − 228 µg/(m·mm²) (pγ in N/mm²)"/>
      <Item name="USFD" value="2" description="USFD Tγ/A law (Braghin et al. 2006): k = 5.3·x (x &lt; 10.4), 55 (10.4 … 77.2), 61.9·x − 4778.7 µg/(m·mm²); the boundary at 77.2 per usfdPolicy"/>
      <Item name="Archard" value="3" description="Archard with the KTH wear map (Jendel 2002): depth K·p·s_slid/H, K from the sliding velocity and p/H; always the distance slid"/>
    </EnumerationType>
    <EnumerationType name="WearDistance">
      <Item name="rolled" value="1" description="the distance rolled over the element (k is per metre rolled)"/>
      <Item name="slid" value="2" description="the distance slid, |slip| × the distance rolled (about 1000× less wear)"/>
    </EnumerationType>
    <EnumerationType name="WearSlip">
      <Item name="actual" value="1" description="FASTSIM&apos;s actual slip of the element (zero where it adheres)"/>
      <Item name="rigid" value="2" description="the rigid slip of the element, where it slides"/>
    </EnumerationType>
    <EnumerationType name="UsfdPolicy">
      <Item name="continuous" value="1" description="k = max(55, 61.9·x − 4778.7) above 10.4: the severe plateau goes on until the catastrophic line overtakes it at x ≈ 78.09"/>
      <Item name="asPublished" value="2" description="the published branches, with the drop from 55 to ≈ 0 at 77.2"/>
    </EnumerationType>
    <EnumerationType name="ProfileUpdate">
      <Item name="none" value="1" description="never: the wear accumulates, the contact stays on the unworn profiles"/>
      <Item name="distance" value="2" description="after a step in which the distance rolled since the last update reaches profileUpdateDistance"/>
      <Item name="depth" value="3" description="after a step in which the depth added since the last update reaches profileUpdateDepth at some grid point"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: an illegal call, a bad argument, a refused parameter or input (always reported)"/>
    <Category name="logStatusWarning" description="Warnings: an input clamped, a solve that did not converge (always reported)"/>
    <Category name="logEvents" description="Contact events: a patch appearing or disappearing"/>
    <Category name="logCalls" description="Every FMI function call, by name, with the state it finds (debugging an importer)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time (the independent variable; fmi3DoStep's lastSuccessfulTime reports it)" causality="independent" variability="continuous" unit="s"/>
    <String name="wheelProfile" valueReference="4001" description="Wheel profile (left; the right too when wheelProfileRight is empty): a built-in name (LMA, S1002), a file in the FMU&apos;s resources/ folder, or an absolute path (text/CSV, Simpack .prw, MiniProf .whl/.ban)" causality="parameter" variability="fixed">
      <Start value="LMA"/>
    </String>
    <String name="railProfile" valueReference="4002" description="Rail profile (left; the right too when railProfileRight is empty), uncanted: a built-in name (CHN60, 60E1), a file in resources/, or an absolute path (text/CSV, Simpack .prr, MiniProf .ban)" causality="parameter" variability="fixed">
      <Start value="CHN60"/>
    </String>
    <String name="wheelProfileRight" valueReference="4003" description="Right wheel profile as wheelProfile; empty = the mirror image of the left one" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <String name="railProfileRight" valueReference="4004" description="Right rail profile as railProfile; empty = the mirror image of the left one" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Float64 name="nominalRadius" valueReference="1" description="Nominal rolling radius r0 at the wheel profile&apos;s origin (CRH2: 0.43 m, 860 mm new wheels)" causality="parameter" variability="fixed" unit="m" start="0.43" min="0.1" max="1.0"/>
    <Float64 name="flangeBackSpacing" valueReference="2" description="Distance between the back faces of the two wheels (LMA/CRH: 1.353 m, S1002 benchmark: 1.360 m)" causality="parameter" variability="fixed" unit="m" start="1.353" min="0.4" max="2.4"/>
    <Float64 name="gauge" valueReference="3" description="Track gauge between the rails&apos; gauge points" causality="parameter" variability="fixed" unit="m" start="1.435" min="0.5" max="2.5"/>
    <Float64 name="gaugeMeasuringDepth" valueReference="4" description="Depth below the top of the rail at which the gauge is measured (China 0.016 m, Europe 0.014 m)" causality="parameter" variability="fixed" unit="m" start="0.016" min="0.0" max="0.04"/>
    <Float64 name="railCant" valueReference="5" description="Rail inclination as a tangent (1:40 = 0.025), the top tilting toward the track centre; 0 for an already canted rail file" causality="parameter" variability="fixed" unit="1" start="0.025" min="-0.2" max="0.2"/>
    <Float64 name="profileOriginOffset" valueReference="6" description="Lateral distance from a wheel&apos;s back face to its profile origin, the nominal rolling circle (LMA, S1002: 0.07 m)" causality="parameter" variability="fixed" unit="m" start="0.07" min="0.0" max="0.2"/>
    <Float64 name="youngsModulus" valueReference="7" description="Young&apos;s modulus E of wheel and rail" causality="parameter" variability="fixed" unit="Pa" start="210000000000.0" min="1000000000.0" max="1000000000000.0"/>
    <Float64 name="poissonRatio" valueReference="8" description="Poisson&apos;s ratio of wheel and rail" causality="parameter" variability="fixed" unit="1" start="0.3" min="0.0" max="0.49"/>
    <Float64 name="density" valueReference="9" description="Density of the wheel material: converts the Tγ/A wear laws&apos; mass loss into depth, and the worn depth into the worn mass S.wornMass" causality="parameter" variability="fixed" unit="kg/m3" start="7800.0" min="1000.0" max="20000.0"/>
    <Float64 name="creepReduction" valueReference="10" description="Factor on Kalker&apos;s creep coefficients (1 = none; 0.3–0.7 for real, contaminated surfaces)" causality="parameter" variability="fixed" unit="1" start="1.0" min="0.01" max="1.0"/>
    <Float64 name="maxPenetration" valueReference="11" description="Largest normal interpenetration of wheel and rail accepted at a patch; beyond it the pose is refused as not a contact state (derailed, or a wrong ws.z)" causality="parameter" variability="fixed" unit="m" start="0.002" min="1e-5" max="0.05"/>
    <Float64 name="kpEpsilon" valueReference="12" description="Kik-Piotrowski&apos;s constant virtual-penetration reduction factor (contactModel = KP; RNHM replaces it by its geometry-dependent factor)" causality="parameter" variability="fixed" unit="1" start="0.55" min="0.1" max="1.0"/>
    <Float64 name="hardness" valueReference="13" description="Hardness H of the wheel material for the Archard wear law: depth K·p·s_slid/H (wheel steel ≈ 290 HB ≈ 2.8 GPa; an assumption)" causality="parameter" variability="fixed" unit="Pa" start="2800000000.0" min="100000000.0" max="10000000000.0"/>
    <Float64 name="wearScale" valueReference="14" description="Factor on the wear increments, for accelerated wear simulation: a step of length h adds the wear of wearScale × the revolutions turned in h (1 = physical; 0 = no wear accumulates)" causality="parameter" variability="fixed" unit="1" start="1.0" min="0.0" max="1000000000.0"/>
    <Float64 name="wearGridFrom" valueReference="15" description="Flange-side end of the wear grid: the lateral profile coordinate y_p of its first point on each (unworn) wheel profile, clamped to the profile (the default −0.06 m lies past the flange top of LMA and S1002)" causality="parameter" variability="fixed" unit="m" start="-0.06" min="-0.1" max="0.1"/>
    <Float64 name="wearGridTo" valueReference="16" description="Field-side end of the wear grid: the lateral profile coordinate y_p of its last point, clamped to the profile; the points lie uniform in arc length between the two ends" causality="parameter" variability="fixed" unit="m" start="0.05" min="-0.1" max="0.1"/>
    <Float64 name="profileUpdateDistance" valueReference="17" description="profileUpdate = distance: the distance rolled (the sum of |speed|·h) between two profile updates" causality="parameter" variability="fixed" unit="m" start="1000000.0" min="1.0" max="1000000000000.0"/>
    <Float64 name="profileUpdateDepth" valueReference="18" description="profileUpdate = depth: the wear depth added since the last update at any grid point of either wheel that triggers an update" causality="parameter" variability="fixed" unit="m" start="0.0001" min="1e-7" max="0.01"/>
    <Float64 name="wearSmoothing" valueReference="19" description="Standard deviation σ of the Gaussian with which the accumulated depth is smoothed along the profile (arc length) when a profile update applies it (0 = none)" causality="parameter" variability="fixed" unit="m" start="0.002" min="0.0" max="0.05"/>
    <Float64 name="loadTolerance" valueReference="20" description="Relative tolerance of the prescribed-load solves: on each wheel&apos;s vertical force against its load and on the creep forces&apos; vertical parts; the pose is solved to 10 mm × this (1e-5 mm at the default 1e-6: the forces then lie within 0.03 N of Fx, Fy and 2e-6 of the load in Fz of the tight solution)" causality="parameter" variability="fixed" unit="1" start="1e-6" min="1e-12" max="0.001"/>
    <Enumeration name="contactModel" valueReference="3101" description="Normal contact model" causality="parameter" variability="fixed" declaredType="ContactModel" start="3" min="1" max="3"/>
    <Enumeration name="rigidSlip" valueReference="3102" description="Rigid slip in the patch: on the tangent plane, or on the curved contact surface" causality="parameter" variability="fixed" declaredType="RigidSlip" start="2" min="1" max="3"/>
    <Enumeration name="normalMode" valueReference="3103" description="Normal problem: forces from the pose, or quasi-static with prescribed wheel loads" causality="parameter" variability="fixed" declaredType="NormalMode" start="2" min="1" max="3"/>
    <Enumeration name="omegaMode" valueReference="3104" description="Angular velocity of the wheelset: the input ws.omega, or solved for free rolling" causality="parameter" variability="fixed" declaredType="OmegaMode" start="1" min="1" max="2"/>
    <Enumeration name="tractionBound" valueReference="3105" description="Traction bound μ·p(x, y) of FASTSIM on a Hertz patch: the Hertz (elliptic) pressure or FASTSIM&apos;s classic parabolic one" causality="parameter" variability="fixed" declaredType="TractionBound" start="1" min="1" max="2"/>
    <Enumeration name="wearLaw" valueReference="3106" description="Local wear law" causality="parameter" variability="fixed" declaredType="WearLaw" start="1" min="1" max="3"/>
    <Enumeration name="wearDistance" valueReference="3107" description="Distance reading of the Tγ/A wear laws (Yang, USFD): k multiplies the distance rolled or the distance slid (Archard always uses the distance slid)" causality="parameter" variability="fixed" declaredType="WearDistance" start="1" min="1" max="2"/>
    <Enumeration name="wearSlip" valueReference="3108" description="Slip in the wear index pγ = |traction|·|slip|: the tangential model&apos;s actual slip (strip theory or FASTSIM) or the rigid slip" causality="parameter" variability="fixed" declaredType="WearSlip" start="1" min="1" max="2"/>
    <Enumeration name="usfdPolicy" valueReference="3109" description="The USFD law at Tγ/A = 77.2 N/mm² (wearLaw = USFD)" causality="parameter" variability="fixed" declaredType="UsfdPolicy" start="1" min="1" max="2"/>
    <Enumeration name="profileUpdate" valueReference="3110" description="Profile update: when the accumulated wear, smoothed by wearSmoothing, is applied to the wheel profiles (always from the unworn profiles and the total depth)" causality="parameter" variability="fixed" declaredType="ProfileUpdate" start="1" min="1" max="3"/>
    <Enumeration name="tangentialModel" valueReference="3111" description="Tangential contact model: strip theory in closed form (frictional work and wear independent of the element grid), or FASTSIM on the grid" causality="parameter" variability="fixed" declaredType="TangentialModel" start="1" min="1" max="2"/>
    <Int32 name="strips" valueReference="3001" description="Patch grid: lateral strips per patch (the strip theory solves each in closed form; the normal patch, FASTSIM and the wear mapping use them)" causality="parameter" variability="fixed" start="24" min="2" max="400"/>
    <Int32 name="elements" valueReference="3002" description="Patch grid: elements per strip along the rolling direction (the normal pressure and FASTSIM; the strip theory needs none)" causality="parameter" variability="fixed" start="20" min="2" max="400"/>
    <Float64 name="creepRegularisationSpeed" valueReference="40" description="Below this |speed| the creepages are divided by a regularised speed V_reg·(1 + (V/V_reg)²)/2 instead of |V| (C1-continuous, never below V_reg/2), so they stay finite at standstill" causality="local" variability="constant" unit="m/s" start="0.1" min="0.1" max="0.1"/>
    <Float64 name="wearGrid" valueReference="10000" description="The left wheel&apos;s wear grid: the lateral profile coordinate y_p of a point on the unworn left wheel profile, the points uniform in arc length from wearGridFrom to wearGridTo (an array over the 201 wear grid points)" causality="calculatedParameter" variability="fixed" unit="m" min="-0.5" max="0.5">
      <Dimension start="201"/>
    </Float64>
    <Float64 name="wearGridRight" valueReference="20000" description="The right wheel&apos;s wear grid: the lateral profile coordinate y_p of a point on the unworn right wheel profile, the points uniform in arc length from wearGridFrom to wearGridTo (an array over the 201 wear grid points)" causality="calculatedParameter" variability="fixed" unit="m" min="-0.5" max="0.5">
      <Dimension start="201"/>
    </Float64>
    <Float64 name="speed" valueReference="100" description="Forward speed V of the wheelset along the track; negative for reverse running. Below creepRegularisationSpeed the creepages are regularised" causality="input" variability="continuous" unit="m/s" start="83.33333333333333" min="-250.0" max="250.0"/>
    <Float64 name="ws.y" valueReference="101" description="Lateral shift of the wheelset centre relative to the track centre line, positive toward the left rail" causality="input" variability="continuous" unit="m" start="0.0" min="-0.1" max="0.1"/>
    <Float64 name="ws.z" valueReference="102" description="Vertical position of the wheelset, positive up; 0 = both wheels just touch at ws.y = 0, ws.roll = 0 (penetration mode; the prescribed-load modes solve it)" causality="input" variability="continuous" unit="m" start="0.0" min="-0.1" max="0.1"/>
    <Float64 name="ws.roll" valueReference="103" description="Roll of the wheelset about x, positive lifts the left wheel (penetration mode; prescribedLoad solves it)" causality="input" variability="continuous" unit="rad" start="0.0" min="-0.1" max="0.1"/>
    <Float64 name="ws.yaw" valueReference="104" description="Yaw of the wheelset about z relative to the track" causality="input" variability="continuous" unit="rad" start="0.0" min="-0.1" max="0.1"/>
    <Float64 name="ws.vy" valueReference="105" description="Lateral velocity of the wheelset centre relative to the track" causality="input" variability="continuous" unit="m/s" start="0.0" min="-50.0" max="50.0"/>
    <Float64 name="ws.vz" valueReference="106" description="Vertical velocity of the wheelset centre" causality="input" variability="continuous" unit="m/s" start="0.0" min="-50.0" max="50.0"/>
    <Float64 name="ws.rollRate" valueReference="107" description="Roll rate of the wheelset" causality="input" variability="continuous" unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    <Float64 name="ws.yawRate" valueReference="108" description="Yaw rate of the wheelset relative to the track" causality="input" variability="continuous" unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    <Float64 name="ws.omega" valueReference="109" description="Angular velocity of the wheelset about its axle, positive for forward rolling (pure rolling at r0: speed/nominalRadius); with omegaMode = freeRolling the starting guess" causality="input" variability="continuous" unit="rad/s" start="193.7984496124031" min="-2000.0" max="2000.0"/>
    <Float64 name="track.curvature" valueReference="110" description="Curvature of the track centre line, positive for a curve to the left (1/radius)" causality="input" variability="continuous" unit="1/m" start="0.0" min="-0.1" max="0.1"/>
    <Float64 name="friction" valueReference="111" description="Coefficient of friction μ between wheel and rail (dry ≈ 0.3–0.4, wet ≈ 0.2, lubricated ≈ 0.1)" causality="input" variability="continuous" unit="1" start="0.3" min="0.0" max="2.0"/>
    <Float64 name="load.left" valueReference="112" description="Vertical load of the left wheel on its rail (track frame) for the prescribed-load modes; a negative load is clamped to 0 (status bit 1)" causality="input" variability="continuous" unit="N" start="73500.0" min="-10000000.0" max="10000000.0"/>
    <Float64 name="load.right" valueReference="113" description="Vertical load of the right wheel, as load.left" causality="input" variability="continuous" unit="N" start="73500.0" min="-10000000.0" max="10000000.0"/>
    <Float64 name="rail.left.y" valueReference="120" description="Lateral displacement of the left rail from its nominal place (track frame, positive to the left)" causality="input" variability="continuous" unit="m" start="0.0" min="-0.05" max="0.05"/>
    <Float64 name="rail.left.z" valueReference="121" description="Vertical displacement of the left rail (positive up)" causality="input" variability="continuous" unit="m" start="0.0" min="-0.05" max="0.05"/>
    <Float64 name="rail.left.roll" valueReference="122" description="Roll of the left rail about +x through its profile origin, on top of the cant" causality="input" variability="continuous" unit="rad" start="0.0" min="-0.1" max="0.1"/>
    <Float64 name="rail.left.vy" valueReference="123" description="Lateral velocity of the left rail" causality="input" variability="continuous" unit="m/s" start="0.0" min="-50.0" max="50.0"/>
    <Float64 name="rail.left.vz" valueReference="124" description="Vertical velocity of the left rail" causality="input" variability="continuous" unit="m/s" start="0.0" min="-50.0" max="50.0"/>
    <Float64 name="rail.left.rollRate" valueReference="125" description="Roll rate of the left rail" causality="input" variability="continuous" unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    <Float64 name="rail.right.y" valueReference="130" description="Lateral displacement of the right rail from its nominal place (track frame, positive to the left)" causality="input" variability="continuous" unit="m" start="0.0" min="-0.05" max="0.05"/>
    <Float64 name="rail.right.z" valueReference="131" description="Vertical displacement of the right rail (positive up)" causality="input" variability="continuous" unit="m" start="0.0" min="-0.05" max="0.05"/>
    <Float64 name="rail.right.roll" valueReference="132" description="Roll of the right rail about +x through its profile origin, on top of the cant" causality="input" variability="continuous" unit="rad" start="0.0" min="-0.1" max="0.1"/>
    <Float64 name="rail.right.vy" valueReference="133" description="Lateral velocity of the right rail" causality="input" variability="continuous" unit="m/s" start="0.0" min="-50.0" max="50.0"/>
    <Float64 name="rail.right.vz" valueReference="134" description="Vertical velocity of the right rail" causality="input" variability="continuous" unit="m/s" start="0.0" min="-50.0" max="50.0"/>
    <Float64 name="rail.right.rollRate" valueReference="135" description="Roll rate of the right rail" causality="input" variability="continuous" unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    <Float64 name="distance" valueReference="200" description="Distance run since the start: the integral of speed over the communication steps (part of the FMU state)" causality="output" variability="continuous" unit="m" min="-1000000000000.0" max="1000000000000.0"/>
    <Float64 name="solved.z" valueReference="201" description="The wheelset&apos;s z used: ws.z in penetration mode, solved in prescribedLoad" causality="output" variability="continuous" unit="m" min="-0.1" max="0.1"/>
    <Float64 name="solved.roll" valueReference="202" description="The wheelset&apos;s roll used: ws.roll in penetration mode, solved in prescribedLoad" causality="output" variability="continuous" unit="rad" min="-0.1" max="0.1"/>
    <Float64 name="solved.omega" valueReference="203" description="The angular velocity used: ws.omega, or solved for free rolling" causality="output" variability="continuous" unit="rad/s" min="-2000.0" max="2000.0"/>
    <Float64 name="left.Fx" valueReference="1000" description="left wheel: total force of the rail on the wheelset, x (track frame)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.Fy" valueReference="1001" description="left wheel: total force of the rail on the wheelset, y (track frame, to the left)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.Fz" valueReference="1002" description="left wheel: total force of the rail on the wheelset, z (track frame, up): the wheel&apos;s vertical load" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.Mx" valueReference="1003" description="left wheel: moment of the rail&apos;s forces about the wheelset centre, x (track frame)" causality="output" variability="continuous" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.My" valueReference="1004" description="left wheel: moment of the rail&apos;s forces about the wheelset centre, y (track frame)" causality="output" variability="continuous" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.Mz" valueReference="1005" description="left wheel: moment of the rail&apos;s forces about the wheelset centre, z (track frame)" causality="output" variability="continuous" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.N" valueReference="1006" description="left wheel: sum of the patches&apos; normal forces" causality="output" variability="continuous" unit="N" min="0.0" max="1000000000.0"/>
    <Float64 name="left.area" valueReference="1007" description="left wheel: sum of the patches&apos; contact areas" causality="output" variability="continuous" unit="m2" min="0.0" max="1.0"/>
    <Float64 name="left.pmax" valueReference="1008" description="left wheel: largest maximum contact pressure of the patches" causality="output" variability="continuous" unit="Pa" min="0.0" max="1000000000000.0"/>
    <Float64 name="left.Tgamma" valueReference="1009" description="left wheel: sum of the patches&apos; Tγ (the integral of |traction|·|slip|, the wear number)" causality="output" variability="continuous" unit="N" min="0.0" max="1000000000.0"/>
    <Int32 name="left.patches" valueReference="3201" description="left wheel: number of contact patches (0 = lifted)" causality="output" variability="discrete" min="0" max="64"/>
    <Float64 name="left.p1.N" valueReference="1100" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): normal force" causality="output" variability="continuous" unit="N" min="0.0" max="1000000000.0"/>
    <Float64 name="left.p1.Tlong" valueReference="1101" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): longitudinal creep force of the rail on the wheel (contact frame, along the track)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.p1.Tlat" valueReference="1102" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): lateral creep force of the rail on the wheel (contact frame, in the contact plane toward the wheel&apos;s field side)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.p1.Mspin" valueReference="1103" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): spin moment about the contact normal" causality="output" variability="continuous" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.p1.creepLong" valueReference="1104" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): longitudinal creepage ξ = (V − ω·r)/V for pure rolling kinematics" causality="output" variability="continuous" unit="1" min="-1000000.0" max="1000000.0"/>
    <Float64 name="left.p1.creepLat" valueReference="1105" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): lateral creepage η (contact frame; KP and RNHM: along the pressure-weighted normal)" causality="output" variability="continuous" unit="1" min="-1000000.0" max="1000000.0"/>
    <Float64 name="left.p1.creepSpin" valueReference="1106" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): spin creepage φ (KP and RNHM: about the pressure-weighted normal, continuous where the initial contact point jumps)" causality="output" variability="continuous" unit="1/m" min="-1000000.0" max="1000000.0"/>
    <Float64 name="left.p1.contactAngle" valueReference="1107" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): contact angle δ, positive when the normal force on the wheel points toward the track centre" causality="output" variability="continuous" unit="rad" min="-1.5707963267948966" max="1.5707963267948966"/>
    <Float64 name="left.p1.rollingRadius" valueReference="1108" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): rolling radius (axle to the wheel&apos;s contact point)" causality="output" variability="continuous" unit="m" min="0.0" max="2.0"/>
    <Float64 name="left.p1.yWheel" valueReference="1109" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the wheel profile, lateral profile coordinate (0 at the nominal rolling circle, positive toward the field side)" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="left.p1.yRail" valueReference="1110" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail profile, lateral profile coordinate (0 at the crown centre, positive toward the field side, uncanted)" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="left.p1.yTrack" valueReference="1111" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail, track frame y (to the left)" causality="output" variability="continuous" unit="m" min="-5.0" max="5.0"/>
    <Float64 name="left.p1.zTrack" valueReference="1112" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail, track frame z (up; 0 at the top of the nominal rail)" causality="output" variability="continuous" unit="m" min="-1.0" max="1.0"/>
    <Float64 name="left.p1.area" valueReference="1113" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): contact area" causality="output" variability="continuous" unit="m2" min="0.0" max="1.0"/>
    <Float64 name="left.p1.pmax" valueReference="1114" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): maximum contact pressure" causality="output" variability="continuous" unit="Pa" min="0.0" max="1000000000000.0"/>
    <Float64 name="left.p1.xTrack" valueReference="1115" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail, track frame x: the longitudinal lead of the contact point (nonzero with yaw)" causality="output" variability="continuous" unit="m" min="-1.0" max="1.0"/>
    <Float64 name="left.p1.Fx" valueReference="1116" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): force of the rail on the wheelset at this patch, track frame x (the rail carries its opposite at the patch&apos;s rail point)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.p1.Fy" valueReference="1117" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): force of the rail on the wheelset at this patch, track frame y" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.p1.Fz" valueReference="1118" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): force of the rail on the wheelset at this patch, track frame z" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.p1.Tgamma" valueReference="1119" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): Tγ of the patch: the integral of |traction|·|slip|" causality="output" variability="continuous" unit="N" min="0.0" max="1000000000.0"/>
    <Float64 name="left.p1.adhesion" valueReference="1120" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): fraction of the patch area in adhesion" causality="output" variability="continuous" unit="1" min="0.0" max="1.0"/>
    <Float64 name="left.p1.semiAxisA" valueReference="1121" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): semi-axis of the (equivalent) contact ellipse along the rolling direction" causality="output" variability="continuous" unit="m" min="0.0" max="1.0"/>
    <Float64 name="left.p1.semiAxisB" valueReference="1122" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): semi-axis of the (equivalent) contact ellipse across" causality="output" variability="continuous" unit="m" min="0.0" max="1.0"/>
    <Float64 name="left.p1.penetration" valueReference="1123" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): normal approach (interpenetration of the undeformed bodies) at the patch" causality="output" variability="continuous" unit="m" min="0.0" max="0.05"/>
    <Float64 name="left.p1.yWheelMin" valueReference="1124" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): lateral extent of the patch on the wheel profile: the smallest lateral profile coordinate y_p its strips cover (on the unworn profile, where the wear grid lies)" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="left.p1.yWheelMax" valueReference="1125" description="left wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): lateral extent of the patch on the wheel profile: the largest lateral profile coordinate y_p its strips cover" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="left.p2.N" valueReference="1200" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): normal force" causality="output" variability="continuous" unit="N" min="0.0" max="1000000000.0"/>
    <Float64 name="left.p2.Tlong" valueReference="1201" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): longitudinal creep force of the rail on the wheel (contact frame, along the track)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.p2.Tlat" valueReference="1202" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): lateral creep force of the rail on the wheel (contact frame, in the contact plane toward the wheel&apos;s field side)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.p2.Mspin" valueReference="1203" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): spin moment about the contact normal" causality="output" variability="continuous" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.p2.creepLong" valueReference="1204" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): longitudinal creepage ξ = (V − ω·r)/V for pure rolling kinematics" causality="output" variability="continuous" unit="1" min="-1000000.0" max="1000000.0"/>
    <Float64 name="left.p2.creepLat" valueReference="1205" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): lateral creepage η (contact frame; KP and RNHM: along the pressure-weighted normal)" causality="output" variability="continuous" unit="1" min="-1000000.0" max="1000000.0"/>
    <Float64 name="left.p2.creepSpin" valueReference="1206" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): spin creepage φ (KP and RNHM: about the pressure-weighted normal, continuous where the initial contact point jumps)" causality="output" variability="continuous" unit="1/m" min="-1000000.0" max="1000000.0"/>
    <Float64 name="left.p2.contactAngle" valueReference="1207" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): contact angle δ, positive when the normal force on the wheel points toward the track centre" causality="output" variability="continuous" unit="rad" min="-1.5707963267948966" max="1.5707963267948966"/>
    <Float64 name="left.p2.rollingRadius" valueReference="1208" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): rolling radius (axle to the wheel&apos;s contact point)" causality="output" variability="continuous" unit="m" min="0.0" max="2.0"/>
    <Float64 name="left.p2.yWheel" valueReference="1209" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the wheel profile, lateral profile coordinate (0 at the nominal rolling circle, positive toward the field side)" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="left.p2.yRail" valueReference="1210" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail profile, lateral profile coordinate (0 at the crown centre, positive toward the field side, uncanted)" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="left.p2.yTrack" valueReference="1211" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail, track frame y (to the left)" causality="output" variability="continuous" unit="m" min="-5.0" max="5.0"/>
    <Float64 name="left.p2.zTrack" valueReference="1212" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail, track frame z (up; 0 at the top of the nominal rail)" causality="output" variability="continuous" unit="m" min="-1.0" max="1.0"/>
    <Float64 name="left.p2.area" valueReference="1213" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): contact area" causality="output" variability="continuous" unit="m2" min="0.0" max="1.0"/>
    <Float64 name="left.p2.pmax" valueReference="1214" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): maximum contact pressure" causality="output" variability="continuous" unit="Pa" min="0.0" max="1000000000000.0"/>
    <Float64 name="left.p2.xTrack" valueReference="1215" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail, track frame x: the longitudinal lead of the contact point (nonzero with yaw)" causality="output" variability="continuous" unit="m" min="-1.0" max="1.0"/>
    <Float64 name="left.p2.Fx" valueReference="1216" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): force of the rail on the wheelset at this patch, track frame x (the rail carries its opposite at the patch&apos;s rail point)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.p2.Fy" valueReference="1217" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): force of the rail on the wheelset at this patch, track frame y" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.p2.Fz" valueReference="1218" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): force of the rail on the wheelset at this patch, track frame z" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="left.p2.Tgamma" valueReference="1219" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): Tγ of the patch: the integral of |traction|·|slip|" causality="output" variability="continuous" unit="N" min="0.0" max="1000000000.0"/>
    <Float64 name="left.p2.adhesion" valueReference="1220" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): fraction of the patch area in adhesion" causality="output" variability="continuous" unit="1" min="0.0" max="1.0"/>
    <Float64 name="left.p2.semiAxisA" valueReference="1221" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): semi-axis of the (equivalent) contact ellipse along the rolling direction" causality="output" variability="continuous" unit="m" min="0.0" max="1.0"/>
    <Float64 name="left.p2.semiAxisB" valueReference="1222" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): semi-axis of the (equivalent) contact ellipse across" causality="output" variability="continuous" unit="m" min="0.0" max="1.0"/>
    <Float64 name="left.p2.penetration" valueReference="1223" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): normal approach (interpenetration of the undeformed bodies) at the patch" causality="output" variability="continuous" unit="m" min="0.0" max="0.05"/>
    <Float64 name="left.p2.yWheelMin" valueReference="1224" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): lateral extent of the patch on the wheel profile: the smallest lateral profile coordinate y_p its strips cover (on the unworn profile, where the wear grid lies)" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="left.p2.yWheelMax" valueReference="1225" description="left wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): lateral extent of the patch on the wheel profile: the largest lateral profile coordinate y_p its strips cover" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="left.wearDepthMax" valueReference="1010" description="left wheel: largest accumulated wear depth on the wear grid (the largest S.wearDepth[i])" causality="output" variability="continuous" unit="m" min="0.0" max="1.0"/>
    <Float64 name="left.wornArea" valueReference="1011" description="left wheel: worn cross-section of the wheel profile: the integral of the accumulated depth along the profile, ∫ δ ds (trapezoid over the grid spacing)" causality="output" variability="continuous" unit="m2" min="0.0" max="1.0"/>
    <Float64 name="left.wornMass" valueReference="1012" description="left wheel: worn mass of the whole wheel (the ring of the worn section): density × ∫ δ · 2π r ds, r the wheel radius at each grid point" causality="output" variability="continuous" unit="kg" min="0.0" max="100000.0"/>
    <Float64 name="left.wearIncrement" valueReference="11000" description="left wheel: wear depth added by the last fmi2DoStep, normal to the profile: the depth per wheel revolution × |solved.omega|·h/2π × wearScale (= V·h/(2πr) revolutions at pure rolling) (an array over the 201 wear grid points)" causality="output" variability="continuous" unit="m" min="0.0" max="1.0">
      <Dimension start="201"/>
    </Float64>
    <Float64 name="left.wearDepth" valueReference="12000" description="left wheel: wear depth accumulated since the start, normal to the unworn profile; part of the FMU state (an array over the 201 wear grid points)" causality="output" variability="continuous" unit="m" min="0.0" max="1.0">
      <Dimension start="201"/>
    </Float64>
    <Float64 name="left.wornProfileY" valueReference="13000" description="left wheel: worn profile, lateral coordinate y_p: the unworn profile&apos;s grid point moved inward along its normal by the accumulated depth (unsmoothed) (an array over the 201 wear grid points)" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5">
      <Dimension start="201"/>
    </Float64>
    <Float64 name="left.wornProfileZ" valueReference="14000" description="left wheel: worn profile, coordinate z_p (radially outward, 0 at the nominal rolling circle): the unworn grid point moved inward along its normal by the accumulated depth (an array over the 201 wear grid points)" causality="output" variability="continuous" unit="m" min="-1.0" max="1.0">
      <Dimension start="201"/>
    </Float64>
    <Float64 name="left.rigidSlipLong" valueReference="15000" description="left wheel: longitudinal rigid slip on the contact trace at the grid point (rigidSlip = plane: ξ − (y − y_c)·φ at the point&apos;s lateral position y in the patch; curved: plus ω·cos δ·Δz/V, interpolated between the patch strips); 0 outside the patches (an array over the 201 wear grid points)" causality="output" variability="continuous" unit="1" min="-1000000.0" max="1000000.0">
      <Dimension start="201"/>
    </Float64>
    <Float64 name="right.Fx" valueReference="2000" description="right wheel: total force of the rail on the wheelset, x (track frame)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.Fy" valueReference="2001" description="right wheel: total force of the rail on the wheelset, y (track frame, to the left)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.Fz" valueReference="2002" description="right wheel: total force of the rail on the wheelset, z (track frame, up): the wheel&apos;s vertical load" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.Mx" valueReference="2003" description="right wheel: moment of the rail&apos;s forces about the wheelset centre, x (track frame)" causality="output" variability="continuous" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.My" valueReference="2004" description="right wheel: moment of the rail&apos;s forces about the wheelset centre, y (track frame)" causality="output" variability="continuous" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.Mz" valueReference="2005" description="right wheel: moment of the rail&apos;s forces about the wheelset centre, z (track frame)" causality="output" variability="continuous" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.N" valueReference="2006" description="right wheel: sum of the patches&apos; normal forces" causality="output" variability="continuous" unit="N" min="0.0" max="1000000000.0"/>
    <Float64 name="right.area" valueReference="2007" description="right wheel: sum of the patches&apos; contact areas" causality="output" variability="continuous" unit="m2" min="0.0" max="1.0"/>
    <Float64 name="right.pmax" valueReference="2008" description="right wheel: largest maximum contact pressure of the patches" causality="output" variability="continuous" unit="Pa" min="0.0" max="1000000000000.0"/>
    <Float64 name="right.Tgamma" valueReference="2009" description="right wheel: sum of the patches&apos; Tγ (the integral of |traction|·|slip|, the wear number)" causality="output" variability="continuous" unit="N" min="0.0" max="1000000000.0"/>
    <Int32 name="right.patches" valueReference="3202" description="right wheel: number of contact patches (0 = lifted)" causality="output" variability="discrete" min="0" max="64"/>
    <Float64 name="right.p1.N" valueReference="2100" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): normal force" causality="output" variability="continuous" unit="N" min="0.0" max="1000000000.0"/>
    <Float64 name="right.p1.Tlong" valueReference="2101" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): longitudinal creep force of the rail on the wheel (contact frame, along the track)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.p1.Tlat" valueReference="2102" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): lateral creep force of the rail on the wheel (contact frame, in the contact plane toward the wheel&apos;s field side)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.p1.Mspin" valueReference="2103" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): spin moment about the contact normal" causality="output" variability="continuous" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.p1.creepLong" valueReference="2104" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): longitudinal creepage ξ = (V − ω·r)/V for pure rolling kinematics" causality="output" variability="continuous" unit="1" min="-1000000.0" max="1000000.0"/>
    <Float64 name="right.p1.creepLat" valueReference="2105" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): lateral creepage η (contact frame; KP and RNHM: along the pressure-weighted normal)" causality="output" variability="continuous" unit="1" min="-1000000.0" max="1000000.0"/>
    <Float64 name="right.p1.creepSpin" valueReference="2106" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): spin creepage φ (KP and RNHM: about the pressure-weighted normal, continuous where the initial contact point jumps)" causality="output" variability="continuous" unit="1/m" min="-1000000.0" max="1000000.0"/>
    <Float64 name="right.p1.contactAngle" valueReference="2107" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): contact angle δ, positive when the normal force on the wheel points toward the track centre" causality="output" variability="continuous" unit="rad" min="-1.5707963267948966" max="1.5707963267948966"/>
    <Float64 name="right.p1.rollingRadius" valueReference="2108" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): rolling radius (axle to the wheel&apos;s contact point)" causality="output" variability="continuous" unit="m" min="0.0" max="2.0"/>
    <Float64 name="right.p1.yWheel" valueReference="2109" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the wheel profile, lateral profile coordinate (0 at the nominal rolling circle, positive toward the field side)" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="right.p1.yRail" valueReference="2110" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail profile, lateral profile coordinate (0 at the crown centre, positive toward the field side, uncanted)" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="right.p1.yTrack" valueReference="2111" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail, track frame y (to the left)" causality="output" variability="continuous" unit="m" min="-5.0" max="5.0"/>
    <Float64 name="right.p1.zTrack" valueReference="2112" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail, track frame z (up; 0 at the top of the nominal rail)" causality="output" variability="continuous" unit="m" min="-1.0" max="1.0"/>
    <Float64 name="right.p1.area" valueReference="2113" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): contact area" causality="output" variability="continuous" unit="m2" min="0.0" max="1.0"/>
    <Float64 name="right.p1.pmax" valueReference="2114" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): maximum contact pressure" causality="output" variability="continuous" unit="Pa" min="0.0" max="1000000000000.0"/>
    <Float64 name="right.p1.xTrack" valueReference="2115" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail, track frame x: the longitudinal lead of the contact point (nonzero with yaw)" causality="output" variability="continuous" unit="m" min="-1.0" max="1.0"/>
    <Float64 name="right.p1.Fx" valueReference="2116" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): force of the rail on the wheelset at this patch, track frame x (the rail carries its opposite at the patch&apos;s rail point)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.p1.Fy" valueReference="2117" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): force of the rail on the wheelset at this patch, track frame y" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.p1.Fz" valueReference="2118" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): force of the rail on the wheelset at this patch, track frame z" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.p1.Tgamma" valueReference="2119" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): Tγ of the patch: the integral of |traction|·|slip|" causality="output" variability="continuous" unit="N" min="0.0" max="1000000000.0"/>
    <Float64 name="right.p1.adhesion" valueReference="2120" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): fraction of the patch area in adhesion" causality="output" variability="continuous" unit="1" min="0.0" max="1.0"/>
    <Float64 name="right.p1.semiAxisA" valueReference="2121" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): semi-axis of the (equivalent) contact ellipse along the rolling direction" causality="output" variability="continuous" unit="m" min="0.0" max="1.0"/>
    <Float64 name="right.p1.semiAxisB" valueReference="2122" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): semi-axis of the (equivalent) contact ellipse across" causality="output" variability="continuous" unit="m" min="0.0" max="1.0"/>
    <Float64 name="right.p1.penetration" valueReference="2123" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): normal approach (interpenetration of the undeformed bodies) at the patch" causality="output" variability="continuous" unit="m" min="0.0" max="0.05"/>
    <Float64 name="right.p1.yWheelMin" valueReference="2124" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): lateral extent of the patch on the wheel profile: the smallest lateral profile coordinate y_p its strips cover (on the unworn profile, where the wear grid lies)" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="right.p1.yWheelMax" valueReference="2125" description="right wheel, patch 1 (numbered from the field side, keeps its number while it exists, zero when absent): lateral extent of the patch on the wheel profile: the largest lateral profile coordinate y_p its strips cover" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="right.p2.N" valueReference="2200" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): normal force" causality="output" variability="continuous" unit="N" min="0.0" max="1000000000.0"/>
    <Float64 name="right.p2.Tlong" valueReference="2201" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): longitudinal creep force of the rail on the wheel (contact frame, along the track)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.p2.Tlat" valueReference="2202" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): lateral creep force of the rail on the wheel (contact frame, in the contact plane toward the wheel&apos;s field side)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.p2.Mspin" valueReference="2203" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): spin moment about the contact normal" causality="output" variability="continuous" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.p2.creepLong" valueReference="2204" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): longitudinal creepage ξ = (V − ω·r)/V for pure rolling kinematics" causality="output" variability="continuous" unit="1" min="-1000000.0" max="1000000.0"/>
    <Float64 name="right.p2.creepLat" valueReference="2205" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): lateral creepage η (contact frame; KP and RNHM: along the pressure-weighted normal)" causality="output" variability="continuous" unit="1" min="-1000000.0" max="1000000.0"/>
    <Float64 name="right.p2.creepSpin" valueReference="2206" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): spin creepage φ (KP and RNHM: about the pressure-weighted normal, continuous where the initial contact point jumps)" causality="output" variability="continuous" unit="1/m" min="-1000000.0" max="1000000.0"/>
    <Float64 name="right.p2.contactAngle" valueReference="2207" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): contact angle δ, positive when the normal force on the wheel points toward the track centre" causality="output" variability="continuous" unit="rad" min="-1.5707963267948966" max="1.5707963267948966"/>
    <Float64 name="right.p2.rollingRadius" valueReference="2208" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): rolling radius (axle to the wheel&apos;s contact point)" causality="output" variability="continuous" unit="m" min="0.0" max="2.0"/>
    <Float64 name="right.p2.yWheel" valueReference="2209" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the wheel profile, lateral profile coordinate (0 at the nominal rolling circle, positive toward the field side)" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="right.p2.yRail" valueReference="2210" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail profile, lateral profile coordinate (0 at the crown centre, positive toward the field side, uncanted)" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="right.p2.yTrack" valueReference="2211" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail, track frame y (to the left)" causality="output" variability="continuous" unit="m" min="-5.0" max="5.0"/>
    <Float64 name="right.p2.zTrack" valueReference="2212" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail, track frame z (up; 0 at the top of the nominal rail)" causality="output" variability="continuous" unit="m" min="-1.0" max="1.0"/>
    <Float64 name="right.p2.area" valueReference="2213" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): contact area" causality="output" variability="continuous" unit="m2" min="0.0" max="1.0"/>
    <Float64 name="right.p2.pmax" valueReference="2214" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): maximum contact pressure" causality="output" variability="continuous" unit="Pa" min="0.0" max="1000000000000.0"/>
    <Float64 name="right.p2.xTrack" valueReference="2215" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): contact point on the rail, track frame x: the longitudinal lead of the contact point (nonzero with yaw)" causality="output" variability="continuous" unit="m" min="-1.0" max="1.0"/>
    <Float64 name="right.p2.Fx" valueReference="2216" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): force of the rail on the wheelset at this patch, track frame x (the rail carries its opposite at the patch&apos;s rail point)" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.p2.Fy" valueReference="2217" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): force of the rail on the wheelset at this patch, track frame y" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.p2.Fz" valueReference="2218" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): force of the rail on the wheelset at this patch, track frame z" causality="output" variability="continuous" unit="N" min="-1000000000.0" max="1000000000.0"/>
    <Float64 name="right.p2.Tgamma" valueReference="2219" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): Tγ of the patch: the integral of |traction|·|slip|" causality="output" variability="continuous" unit="N" min="0.0" max="1000000000.0"/>
    <Float64 name="right.p2.adhesion" valueReference="2220" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): fraction of the patch area in adhesion" causality="output" variability="continuous" unit="1" min="0.0" max="1.0"/>
    <Float64 name="right.p2.semiAxisA" valueReference="2221" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): semi-axis of the (equivalent) contact ellipse along the rolling direction" causality="output" variability="continuous" unit="m" min="0.0" max="1.0"/>
    <Float64 name="right.p2.semiAxisB" valueReference="2222" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): semi-axis of the (equivalent) contact ellipse across" causality="output" variability="continuous" unit="m" min="0.0" max="1.0"/>
    <Float64 name="right.p2.penetration" valueReference="2223" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): normal approach (interpenetration of the undeformed bodies) at the patch" causality="output" variability="continuous" unit="m" min="0.0" max="0.05"/>
    <Float64 name="right.p2.yWheelMin" valueReference="2224" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): lateral extent of the patch on the wheel profile: the smallest lateral profile coordinate y_p its strips cover (on the unworn profile, where the wear grid lies)" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="right.p2.yWheelMax" valueReference="2225" description="right wheel, patch 2 (numbered from the field side, keeps its number while it exists, zero when absent): lateral extent of the patch on the wheel profile: the largest lateral profile coordinate y_p its strips cover" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5"/>
    <Float64 name="right.wearDepthMax" valueReference="2010" description="right wheel: largest accumulated wear depth on the wear grid (the largest S.wearDepth[i])" causality="output" variability="continuous" unit="m" min="0.0" max="1.0"/>
    <Float64 name="right.wornArea" valueReference="2011" description="right wheel: worn cross-section of the wheel profile: the integral of the accumulated depth along the profile, ∫ δ ds (trapezoid over the grid spacing)" causality="output" variability="continuous" unit="m2" min="0.0" max="1.0"/>
    <Float64 name="right.wornMass" valueReference="2012" description="right wheel: worn mass of the whole wheel (the ring of the worn section): density × ∫ δ · 2π r ds, r the wheel radius at each grid point" causality="output" variability="continuous" unit="kg" min="0.0" max="100000.0"/>
    <Float64 name="right.wearIncrement" valueReference="21000" description="right wheel: wear depth added by the last fmi2DoStep, normal to the profile: the depth per wheel revolution × |solved.omega|·h/2π × wearScale (= V·h/(2πr) revolutions at pure rolling) (an array over the 201 wear grid points)" causality="output" variability="continuous" unit="m" min="0.0" max="1.0">
      <Dimension start="201"/>
    </Float64>
    <Float64 name="right.wearDepth" valueReference="22000" description="right wheel: wear depth accumulated since the start, normal to the unworn profile; part of the FMU state (an array over the 201 wear grid points)" causality="output" variability="continuous" unit="m" min="0.0" max="1.0">
      <Dimension start="201"/>
    </Float64>
    <Float64 name="right.wornProfileY" valueReference="23000" description="right wheel: worn profile, lateral coordinate y_p: the unworn profile&apos;s grid point moved inward along its normal by the accumulated depth (unsmoothed) (an array over the 201 wear grid points)" causality="output" variability="continuous" unit="m" min="-0.5" max="0.5">
      <Dimension start="201"/>
    </Float64>
    <Float64 name="right.wornProfileZ" valueReference="24000" description="right wheel: worn profile, coordinate z_p (radially outward, 0 at the nominal rolling circle): the unworn grid point moved inward along its normal by the accumulated depth (an array over the 201 wear grid points)" causality="output" variability="continuous" unit="m" min="-1.0" max="1.0">
      <Dimension start="201"/>
    </Float64>
    <Float64 name="right.rigidSlipLong" valueReference="25000" description="right wheel: longitudinal rigid slip on the contact trace at the grid point (rigidSlip = plane: ξ − (y − y_c)·φ at the point&apos;s lateral position y in the patch; curved: plus ω·cos δ·Δz/V, interpolated between the patch strips); 0 outside the patches (an array over the 201 wear grid points)" causality="output" variability="continuous" unit="1" min="-1000000.0" max="1000000.0">
      <Dimension start="201"/>
    </Float64>
    <Int32 name="status" valueReference="3203" description="Status bitmask of the last evaluation: 1 clamped input, 2 two-point contact, 4 a solve did not converge, 8 conformal patch (floored curvature), 16 contact at a profile end, 32 a non-Hertzian patch cut at its lateral scan limit, 64 wear outside the wear grid not accumulated, 128 a Hertz contact point in a flat gap (its single point, and its forces, can jump), 256 more than two patches on a wheel (the totals count them all), 512 speed below creepRegularisationSpeed" causality="output" variability="discrete" min="0" max="65535"/>
    <Int32 name="profileUpdates" valueReference="3204" description="Number of profile updates since the start: the contact runs on the wheels worn by the wear accumulated up to the last one (part of the FMU state)" causality="output" variability="discrete" min="0" max="2147483647"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200" dependencies=""/>
    <Output valueReference="201" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="202" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="203" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1000" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1001" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1002" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1003" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1004" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1005" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1006" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1007" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1008" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1009" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="3201" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1100" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1101" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1102" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1103" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1104" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1105" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1106" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1107" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1108" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1109" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1110" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1111" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1112" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1113" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1114" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1115" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1116" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1117" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1118" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1119" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1120" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1121" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1122" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1123" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1124" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1125" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1200" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1201" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1202" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1203" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1204" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1205" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1206" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1207" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1208" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1209" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1210" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1211" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1212" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1213" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1214" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1215" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1216" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1217" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1218" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1219" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1220" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1221" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1222" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1223" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1224" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1225" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="1010" dependencies=""/>
    <Output valueReference="1011" dependencies=""/>
    <Output valueReference="1012" dependencies=""/>
    <Output valueReference="11000" dependencies=""/>
    <Output valueReference="12000" dependencies=""/>
    <Output valueReference="13000" dependencies=""/>
    <Output valueReference="14000" dependencies=""/>
    <Output valueReference="15000" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2000" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2001" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2002" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2003" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2004" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2005" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2006" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2007" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2008" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2009" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="3202" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2100" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2101" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2102" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2103" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2104" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2105" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2106" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2107" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2108" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2109" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2110" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2111" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2112" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2113" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2114" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2115" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2116" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2117" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2118" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2119" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2120" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2121" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2122" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2123" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2124" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2125" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2200" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2201" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2202" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2203" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2204" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2205" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2206" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2207" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2208" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2209" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2210" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2211" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2212" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2213" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2214" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2215" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2216" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2217" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2218" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2219" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2220" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2221" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2222" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2223" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2224" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2225" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="2010" dependencies=""/>
    <Output valueReference="2011" dependencies=""/>
    <Output valueReference="2012" dependencies=""/>
    <Output valueReference="21000" dependencies=""/>
    <Output valueReference="22000" dependencies=""/>
    <Output valueReference="23000" dependencies=""/>
    <Output valueReference="24000" dependencies=""/>
    <Output valueReference="25000" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="3203" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <Output valueReference="3204" dependencies=""/>
    <InitialUnknown valueReference="10000" dependencies="4001 4003 15 16"/>
    <InitialUnknown valueReference="20000" dependencies="4001 4003 15 16"/>
    <InitialUnknown valueReference="200" dependencies=""/>
    <InitialUnknown valueReference="201" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="202" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="203" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1000" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1001" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1002" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1003" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1004" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1005" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1006" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1007" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1008" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1009" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="3201" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1100" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1101" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1102" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1103" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1104" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1105" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1106" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1107" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1108" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1109" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1110" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1111" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1112" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1113" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1114" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1115" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1116" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1117" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1118" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1119" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1120" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1121" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1122" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1123" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1124" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1125" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1200" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1201" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1202" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1203" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1204" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1205" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1206" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1207" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1208" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1209" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1210" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1211" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1212" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1213" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1214" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1215" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1216" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1217" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1218" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1219" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1220" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1221" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1222" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1223" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1224" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1225" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="1010" dependencies=""/>
    <InitialUnknown valueReference="1011" dependencies=""/>
    <InitialUnknown valueReference="1012" dependencies=""/>
    <InitialUnknown valueReference="11000" dependencies=""/>
    <InitialUnknown valueReference="12000" dependencies=""/>
    <InitialUnknown valueReference="13000" dependencies="4001 4003 15 16"/>
    <InitialUnknown valueReference="14000" dependencies="4001 4003 15 16"/>
    <InitialUnknown valueReference="15000" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 15 16 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2000" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2001" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2002" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2003" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2004" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2005" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2006" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2007" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2008" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2009" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="3202" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2100" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2101" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2102" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2103" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2104" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2105" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2106" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2107" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2108" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2109" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2110" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2111" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2112" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2113" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2114" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2115" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2116" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2117" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2118" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2119" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2120" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2121" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2122" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2123" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2124" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2125" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2200" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2201" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2202" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2203" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2204" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2205" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2206" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2207" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2208" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2209" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2210" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2211" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2212" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2213" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2214" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2215" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2216" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2217" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2218" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2219" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2220" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2221" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2222" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2223" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2224" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2225" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="2010" dependencies=""/>
    <InitialUnknown valueReference="2011" dependencies=""/>
    <InitialUnknown valueReference="2012" dependencies=""/>
    <InitialUnknown valueReference="21000" dependencies=""/>
    <InitialUnknown valueReference="22000" dependencies=""/>
    <InitialUnknown valueReference="23000" dependencies="4001 4003 15 16"/>
    <InitialUnknown valueReference="24000" dependencies="4001 4003 15 16"/>
    <InitialUnknown valueReference="25000" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 15 16 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="3203" dependencies="4001 4002 4003 4004 1 2 3 4 5 6 7 8 10 12 20 3101 3102 3103 3104 3105 3111 3001 3002 100 101 102 103 104 105 106 107 108 109 110 111 112 113 120 121 122 123 124 125 130 131 132 133 134 135"/>
    <InitialUnknown valueReference="3204" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
