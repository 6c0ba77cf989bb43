<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="DrillString"
  guid="{c2491e83-1a4e-ca38-887d-99933c4647fb}"
  description="Lumped axial-torsional drill-string dynamics: benchmark (BM) and downhole-regulator (DR) models"
  author="The drillsim authors"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="drillsim 0.1.0"
  generationDateAndTime="2026-12-23T00:00:00Z"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="DrillString"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="m/rad">
      <BaseUnit m="1" rad="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="m/h" factor="3600.0"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="m3/J">
      <BaseUnit kg="-1" m="1" s="2"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="MJ" factor="1e-6"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="BitProfile">
      <Enumeration>
        <Item name="flat" value="0" description="Flat bit face"/>
        <Item name="cone" value="1" description="Conical bit face of height bit.height"/>
        <Item name="parabola" value="2" description="Parabolic bit face of height bit.height"/>
        <Item name="table" value="3" description="The tabulated profile bit.profile_table"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TopdriveMode">
      <Enumeration>
        <Item name="speed" value="0" description="An ideal source of topdrive.speed, whatever torque it takes"/>
        <Item name="controller" value="1" description="A motor of topdrive.inertia under the built-in PI speed controller on topdrive.speed"/>
        <Item name="torque" value="2" description="A motor of topdrive.inertia driven by the input topdrive.torque"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TopdriveTuning">
      <Enumeration>
        <Item name="manual" value="0" description="The gains topdrive.kp and topdrive.ki as given"/>
        <Item name="soft" value="1" description="Impedance-matched: kp the pipe&apos;s torsional impedance, ki cancelling the inertia at the string&apos;s torsional frequency"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="PipeScheme">
      <Enumeration>
        <Item name="auto" value="0" description="Explicit while solver.step is inside the explicit chain&apos;s stability limit, implicit beyond it"/>
        <Item name="explicit" value="1" description="Stormer-Verlet: the springs at the midpoint, a step limit that falls as 1 / string.elements"/>
        <Item name="implicit" value="2" description="The trapezoidal rule on the springs and dampers, one tridiagonal solve per step, any solver.step (not with friction along well.survey)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Stick, slip, lift-off, touch-down, depth-of-cut limit reached or left, and layer entry of the bit"/>
    <Category name="logStatusError" description="Rejected calls and failed steps (on unless switched off)"/>
    <Category name="logAll" description="Every FMI call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="hookload" valueReference="0" description="Hook load H_0" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="0.0" max="100000000.0" start="420000.0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="topdrive.speed" valueReference="1" description="Top-drive angular velocity Omega_0 (topdrive.mode = controller: the set point)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="-100.0" max="100.0" start="8.377580409572781"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="topdrive.torque" valueReference="2" description="Motor torque of the top drive, used when topdrive.mode = torque (limited to topdrive.torque_max)" causality="input" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="regulator.enabled" valueReference="100" description="true: downhole-regulator (DR) model; false: benchmark model (BM), regulator locked" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="string.M_a" valueReference="101" description="Mass above the regulator (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="5e-324" start="62090.0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="string.M_b" valueReference="102" description="Mass below the regulator (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="5e-324" start="4497.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="string.I_a" valueReference="103" description="Inertia above the regulator (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="5e-324" start="124.2"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="string.I_b" valueReference="104" description="Inertia below the regulator (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="5e-324" start="19.4"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="string.C_p" valueReference="105" description="Pipe torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-6" start="628.3"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="string.D_a" valueReference="106" description="Axial damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="1200000.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="string.D_ta" valueReference="107" description="Torsional damping above the regulator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" start="50.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="string.D_tb" valueReference="108" description="Torsional damping below the regulator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="mud.density" valueReference="109" description="Drilling mud density (below string.steel_density)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.0" start="1200.0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="string.steel_density" valueReference="110" description="Steel density (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="5e-324" start="7850.0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="regulator.lead" valueReference="111" description="Helical spline lead h_b (per turn)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" start="1.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="regulator.K" valueReference="112" description="Regulator spring stiffness K_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" start="1000000.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="regulator.F_pre" valueReference="113" description="Regulator spring preload" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0.0" start="150000.0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="regulator.D" valueReference="114" description="Regulator damper D_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="50000.0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="regulator.stroke" valueReference="115" description="Regulator stroke c_max (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="5e-324" start="0.15"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="bit.radius" valueReference="116" description="Bit radius a (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="5e-324" start="0.1111"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="bit.blades" valueReference="117" description="Number of blades n" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="4"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="bit.zeta" valueReference="118" description="Inclination of the cutting force zeta (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="5e-324" start="0.7"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="bit.xi" valueReference="119" description="Orientation of the wear-flat contact force xi (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="5e-324" start="1.0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="bit.wearflat" valueReference="120" description="Wear-flat length l" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" start="0.0006"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="bit.height" valueReference="121" description="Bit profile height b (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="5e-324" start="0.222"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="bit.profile" valueReference="122" description="Bit profile: 0 flat, 1 cone, 2 parabola, 3 table (bit.profile_table)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="BitProfile" start="1"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="rock.epsilon" valueReference="123" description="Intrinsic specific energy of homogeneous rock (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="MPa" min="5e-324" start="150000000.0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="rock.sigma" valueReference="124" description="Wear-flat contact pressure of homogeneous rock" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="MPa" min="0.0" start="150000000.0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="rock.mu" valueReference="125" description="Wear-flat friction coefficient of homogeneous rock" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.75"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="formation" valueReference="126" description="Layered formation as JSON (empty: homogeneous rock.*)" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="well.inclination" valueReference="127" description="Well inclination Theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="well.delta" valueReference="128" description="Share Delta of the normal force on the upper stabilizer" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="well.mu_w" valueReference="129" description="Stabilizer-wall friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.25"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="well.stabilizer_radius" valueReference="130" description="Stabilizer radius r_s (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="5e-324" start="0.108"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="well.M_ds" valueReference="131" description="Mass of the inclined string section" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="20000.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="solver.step" valueReference="132" description="Internal time step (the default holds the bit-bounce averages within 1 % of converged ones, docs/performance.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="0.01" start="0.0002"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="solver.surface_cells" valueReference="133" description="Cells of the bottom-hole surface on one blade sector" causality="parameter" variability="fixed" initial="exact">
      <Integer min="16" max="1048576" start="4096"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="solver.tolerance" valueReference="134" description="Relative tolerance of the prox Gauss-Seidel iteration (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="5e-324" start="1e-13"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="solver.max_iterations" valueReference="135" description="Cap on Gauss-Seidel sweeps per step" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="200"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="bit.profile_table" valueReference="136" description="Bit profile as JSON [[rho, f], ...] from [0, 0] to [1, 1], used when bit.profile = 3" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="bit.doc_limit" valueReference="137" description="Depth-of-cut limit d_max per blade (cutter exposure; the bit body carries the rest) (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="5e-324" start="0.005"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="string.elements" valueReference="138" description="Elements N of the distributed drill pipe (1: lumped model, the pipe a spring string.C_p)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="pipe.length" valueReference="139" description="Drill pipe length L (above the upper collars) (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="5e-324" start="1500.0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="pipe.outer_diameter" valueReference="140" description="Drill pipe outer diameter (min 1e-323 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-323" start="0.127"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="pipe.inner_diameter" valueReference="141" description="Drill pipe inner diameter (below pipe.outer_diameter) (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="5e-324" start="0.1086"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="pipe.mass_factor" valueReference="142" description="Pipe mass over the body&apos;s rho A L (tool joints; mass only)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1.0" start="1.1"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="pipe.youngs_modulus" valueReference="143" description="Young&apos;s modulus E of the pipe (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="MPa" min="5e-324" start="207000000000.0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="bit.body_ramp" valueReference="144" description="Slope of the bit body&apos;s leading ramp, m of rise per rad of blade travel: the steepest rock the body climbs as it turns (a steeper ledge is met on the ramp); bounds the body&apos;s torque to (ramp + beta) times its force (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/rad" min="5e-324" start="0.05"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="bit.wear_coefficient" valueReference="145" description="Wear coefficient k_w: the wear flats grow as d(l^2) = 2 k_w A dE_f / (n a) with the friction work dE_f on them (0: bit.wearflat stays)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/J" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="rock.abrasiveness" valueReference="146" description="Abrasiveness A of homogeneous rock to the wear flats (wear per unit friction work over the reference rock&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="topdrive.mode" valueReference="147" description="Top drive: 0 speed (ideal source), 1 controller (PI on topdrive.speed), 2 torque (input topdrive.torque)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TopdriveMode" start="0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="topdrive.inertia" valueReference="148" description="Inertia of the top drive&apos;s motor and gearbox on the main shaft (modes controller and torque) (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="5e-324" start="1000.0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="topdrive.kp" valueReference="149" description="Proportional gain of the top drive&apos;s speed controller (tuning manual)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" start="10000.0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="topdrive.ki" valueReference="150" description="Integral gain of the top drive&apos;s speed controller (tuning manual)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" start="20000.0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="topdrive.torque_max" valueReference="151" description="Torque limit of the top drive&apos;s motor (modes controller and torque) (min 5e-324 is the least value accepted: must be above 0.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" displayUnit="kN.m" min="5e-324" start="50000.0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="topdrive.tuning" valueReference="152" description="Speed controller gains: 0 manual (topdrive.kp, topdrive.ki), 1 soft (impedance-matched to the pipe)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TopdriveTuning" start="0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="well.survey" valueReference="153" description="Well trajectory as JSON [[md, inclination, azimuth], ...] in m, rad, rad, joined by minimum curvature (empty: the single well.inclination); friction along the pipe needs string.elements &gt;= 2" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="well.mu_static" valueReference="154" description="Pipe-wall friction coefficient while a pipe node sticks (with well.survey)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.3"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="well.mu_kinetic" valueReference="155" description="Pipe-wall friction coefficient while a pipe node slides, at most well.mu_static (with well.survey)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.25"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="well.bha_length" valueReference="156" description="Length of the assembly below the pipe (collars, regulator, bit): the bit lies at pipe.length + well.bha_length along well.survey" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="150.0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="solver.pipe_scheme" valueReference="157" description="Pipe chain&apos;s stepping: 0 auto (explicit inside its step limit, else implicit), 1 explicit (Stormer-Verlet), 2 implicit (trapezoidal, any step; no friction along well.survey)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="PipeScheme" start="0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="bit.depth" valueReference="200" description="Bit axial position U_b" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="bit.rop" valueReference="201" description="Bit axial velocity (rate of penetration)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="bit.speed" valueReference="202" description="Bit angular velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="bit.wob" valueReference="203" description="Weight on bit W = W_c + W_f + W_body" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="bit.wob_cutting" valueReference="204" description="The cutters&apos; axial force W_c (cutting, and their bearing on the rock while they do not cut)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="bit.wob_contact" valueReference="205" description="Wear-flat contact force W_f" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="bit.tob" valueReference="206" description="Torque on bit T = T_c + T_f + T_body" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="bit.tob_cutting" valueReference="207" description="Cutting torque T_c" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="bit.tob_friction" valueReference="208" description="Wear-flat friction torque T_f" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="bit.depth_of_cut" valueReference="209" description="Depth of cut per blade d" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="bit.stuck" valueReference="210" description="Bit torsionally stuck" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="bit.off_bottom" valueReference="211" description="Bit off bottom (no contact)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="surface.torque" valueReference="212" description="Pipe torque at the top drive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="regulator.contraction" valueReference="213" description="Regulator contraction c" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="formation.layer" valueReference="214" description="Index of the layer at the bit tip (-1 above the formation&apos;s top)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="avg.rop" valueReference="215" description="Average ROP since initialization" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="avg.efficiency" valueReference="216" description="Drilling efficiency since initialization" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="avg.mse" valueReference="217" description="Mechanical specific energy since initialization" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="energy.input" valueReference="218" description="Work of the top drive and of gravity less hookload" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="energy.dissipated" valueReference="219" description="Energy dissipated" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="energy.stored" valueReference="220" description="Kinetic and elastic energy" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="formation.boundary_radius" valueReference="221" description="Radius (over the bit radius) inside which the blade is in the tip&apos;s layer" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="stabilizer.upper_axial" valueReference="222" description="Axial friction force on the upper stabilizer" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="stabilizer.upper_tangential" valueReference="223" description="Tangential friction force on the upper stabilizer" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="stabilizer.lower_axial" valueReference="224" description="Axial friction force on the lower stabilizer" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="stabilizer.lower_tangential" valueReference="225" description="Tangential friction force on the lower stabilizer" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="bit.doc_limited" valueReference="226" description="Depth of cut at the limit bit.doc_limit (the bit body rides on the rock)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="surface.tension" valueReference="227" description="Axial force in the top pipe element, below the top node that carries the hookload: the hookload less that node&apos;s weight, damping and inertia load (N = 1: the hookload)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="pipe.twist" valueReference="228" description="Twist of the pipe Phi_td - Phi_a (top drive over the upper collars)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="pipe.speed_top" valueReference="229" description="Angular velocity at the top of the pipe (the top drive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="pipe.speed_middle" valueReference="230" description="Angular velocity at mid-length of the pipe (N = 1: mean of top and bottom)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="pipe.speed_bottom" valueReference="231" description="Angular velocity at the bottom of the pipe (the upper collars, Phi_a&apos;)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="pipe.velocity_top" valueReference="232" description="Axial velocity at the top of the pipe (N = 1: the upper body&apos;s U&apos;)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="pipe.velocity_middle" valueReference="233" description="Axial velocity at mid-length of the pipe (N = 1: U&apos;)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="pipe.velocity_bottom" valueReference="234" description="Axial velocity at the bottom of the pipe (the upper collars, U&apos;)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="bit.wob_body" valueReference="235" description="Contact force of the bit body at the depth-of-cut limit W_body" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="bit.tob_body" valueReference="236" description="Torque of the bit body T_body: its friction and its contact force&apos;s torque on the rock&apos;s slope" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="bit.wearflat_current" valueReference="237" description="Wear-flat length l now (bit.wearflat grown by wear, bit.wear_coefficient)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="topdrive.motor_torque" valueReference="238" description="Torque of the top drive&apos;s motor over the last step (at the start the pipe&apos;s stationary torque; mode speed: the torque the ideal source takes, surface.torque)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="pipe.wall_torque" valueReference="239" description="Friction torque of the wall on the pipe over the last step, summed over the nodes (against the rotation; 0 without well.survey)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="pipe.wall_drag" valueReference="240" description="Axial friction force of the wall on the pipe over the last step, summed over the nodes (positive up, against a downward motion)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="pipe.wall_normal_force" valueReference="241" description="Normal force of the wall on the pipe over the last step, summed over the nodes (soft-string, at the dynamic tension)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="pipe.stuck_nodes" valueReference="242" description="Pipe nodes that stick to the wall at the end of the last step (of string.elements - 1)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies="1"/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies="2"/>
      <Unknown index="92" dependencies="2"/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
