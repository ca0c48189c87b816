<?xml version="1.0" encoding="UTF-8"?>
<!-- The FMI interface of the SuspendedScreen FMU: the one source of truth for its variables.
     build.rs derives the value references, start values and settable states from this file and
     replaces the guid placeholder with a hash of this file's text (see crates/fmi2-export/README.md). -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="SuspendedScreen"
  guid="@GUID@"
  description="Suspended vibrating screen with a layered feed: a riddle on two ropes with springs, driven by an unbalanced vibrator; four feed layers of four columns on the sieve with impact contacts and stick-slip friction"
  version="0.5.1"
  generationTool="suspended-screen build.rs"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="SuspendedScreen"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="1"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m.s2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Mode changes of the instance: instantiation, initialization, termination, reset, restored states"/>
    <Category name="logStatusError" description="Calls that return fmi2Error, with the function, the state and the offending values"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal: an internal failure of the FMU"/>
    <Category name="logCalls" description="Every call of an FMI function"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>

  <ModelVariables>
    <!-- inputs -->
    <ScalarVariable name="M" valueReference="1" causality="input" variability="continuous" description="M: drive moment on the vibrator, positive in the sense of phi (the default drive sense is negative)">
      <Real unit="N.m" start="0" min="-10000" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="Q_x" valueReference="2" causality="input" variability="continuous" description="Q_x: feeding/discharge force on the body along the riddle, positive down the slope">
      <Real unit="N" start="0" min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="Q_y" valueReference="3" causality="input" variability="continuous" description="Q_y: feeding/discharge force on the body normal to the riddle, positive away from the ground">
      <Real unit="N" start="0" min="-1000000" max="1000000"/>
    </ScalarVariable>

    <!-- outputs -->
    <ScalarVariable name="x" valueReference="10" causality="output" variability="continuous" initial="calculated" description="x: displacement of the body's mass centre c_o along the riddle, positive down the slope, from the unloaded static balance point">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="11" causality="output" variability="continuous" initial="calculated" description="y: displacement of c_o normal to the riddle, positive away from the ground">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="12" causality="output" variability="continuous" initial="calculated" description="alpha: rotation of the body, positive clockwise">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="13" causality="output" variability="continuous" initial="calculated" description="phi: absolute angle of the vibrator's unbalance, positive clockwise">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="14" causality="output" variability="continuous" initial="calculated" description="omega: speed of the vibrator, d(phi)/dt">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="x_dot" valueReference="15" causality="output" variability="continuous" initial="calculated" description="x_dot: velocity of c_o along the riddle">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="y_dot" valueReference="16" causality="output" variability="continuous" initial="calculated" description="y_dot: velocity of c_o normal to the riddle">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_dot" valueReference="17" causality="output" variability="continuous" initial="calculated" description="alpha_dot: angular velocity of the body">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="S1" valueReference="18" causality="output" variability="continuous" initial="calculated" description="S1: force in rope 1 (attached at -a), with hysteresis, never negative (eq. 9)">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="S2" valueReference="19" causality="output" variability="continuous" initial="calculated" description="S2: force in rope 2 (attached at +a), with hysteresis, never negative (eq. 9)">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="P" valueReference="20" causality="output" variability="continuous" initial="calculated" description="P: bearing load, the magnitude of the force (P_x, P_y) between vibrator and body">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_sieve" valueReference="21" causality="output" variability="continuous" initial="calculated" description="F_sieve: normal force of the feed on the sieve, the sum of F0_j over the four columns">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="v_transport" valueReference="22" causality="output" variability="continuous" initial="calculated" description="v_transport: transport velocity of the feed, the mean velocity of the four layers along the riddle, positive down the slope">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_layer1" valueReference="23" causality="output" variability="continuous" initial="calculated" description="x_1: displacement of feed layer 1 (on the sieve) along the riddle">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_layer2" valueReference="24" causality="output" variability="continuous" initial="calculated" description="x_2: displacement of feed layer 2 along the riddle">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_layer3" valueReference="25" causality="output" variability="continuous" initial="calculated" description="x_3: displacement of feed layer 3 along the riddle">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_layer4" valueReference="26" causality="output" variability="continuous" initial="calculated" description="x_4: displacement of feed layer 4 (the top) along the riddle">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="E_mech" valueReference="27" causality="output" variability="continuous" initial="calculated" description="E_mech: mechanical energy of the machine and its feed (kinetic, gravitational, elastic)">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="W_drive" valueReference="28" causality="output" variability="continuous" initial="calculated" description="W_drive: work done by the drive moment M since the start">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="D_bearing" valueReference="29" causality="output" variability="continuous" initial="calculated" description="D_bearing: energy dissipated by the bearing resistance M_o since the start">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="D_rope" valueReference="30" causality="output" variability="continuous" initial="calculated" description="D_rope: energy dissipated by the rope springs' hysteresis since the start">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="D_impact" valueReference="31" causality="output" variability="continuous" initial="calculated" description="D_impact: energy dissipated by the feed's impacts since the start">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="D_friction" valueReference="32" causality="output" variability="continuous" initial="calculated" description="D_friction: energy dissipated by the feed's friction since the start">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="y_11" valueReference="40" causality="output" variability="continuous" initial="calculated" description="y_11: normal displacement of feed element (layer 1, column 1) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_12" valueReference="41" causality="output" variability="continuous" initial="calculated" description="y_12: normal displacement of feed element (layer 1, column 2) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_13" valueReference="42" causality="output" variability="continuous" initial="calculated" description="y_13: normal displacement of feed element (layer 1, column 3) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_14" valueReference="43" causality="output" variability="continuous" initial="calculated" description="y_14: normal displacement of feed element (layer 1, column 4) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_21" valueReference="44" causality="output" variability="continuous" initial="calculated" description="y_21: normal displacement of feed element (layer 2, column 1) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_22" valueReference="45" causality="output" variability="continuous" initial="calculated" description="y_22: normal displacement of feed element (layer 2, column 2) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_23" valueReference="46" causality="output" variability="continuous" initial="calculated" description="y_23: normal displacement of feed element (layer 2, column 3) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_24" valueReference="47" causality="output" variability="continuous" initial="calculated" description="y_24: normal displacement of feed element (layer 2, column 4) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_31" valueReference="48" causality="output" variability="continuous" initial="calculated" description="y_31: normal displacement of feed element (layer 3, column 1) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_32" valueReference="49" causality="output" variability="continuous" initial="calculated" description="y_32: normal displacement of feed element (layer 3, column 2) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_33" valueReference="50" causality="output" variability="continuous" initial="calculated" description="y_33: normal displacement of feed element (layer 3, column 3) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_34" valueReference="51" causality="output" variability="continuous" initial="calculated" description="y_34: normal displacement of feed element (layer 3, column 4) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_41" valueReference="52" causality="output" variability="continuous" initial="calculated" description="y_41: normal displacement of feed element (layer 4, column 1) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_42" valueReference="53" causality="output" variability="continuous" initial="calculated" description="y_42: normal displacement of feed element (layer 4, column 2) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_43" valueReference="54" causality="output" variability="continuous" initial="calculated" description="y_43: normal displacement of feed element (layer 4, column 3) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_44" valueReference="55" causality="output" variability="continuous" initial="calculated" description="y_44: normal displacement of feed element (layer 4, column 4) from its resting place">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_sieve1" valueReference="56" causality="output" variability="continuous" initial="calculated" description="y + p_1·alpha: normal displacement of the sieve under feed column 1">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_sieve2" valueReference="57" causality="output" variability="continuous" initial="calculated" description="y + p_2·alpha: normal displacement of the sieve under feed column 2">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_sieve3" valueReference="58" causality="output" variability="continuous" initial="calculated" description="y + p_3·alpha: normal displacement of the sieve under feed column 3">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_sieve4" valueReference="59" causality="output" variability="continuous" initial="calculated" description="y + p_4·alpha: normal displacement of the sieve under feed column 4">
      <Real unit="m"/>
    </ScalarVariable>

    <!-- parameters of the machine (docs/model.md, "Parameters and defaults"; case "throw 3.2") -->
    <ScalarVariable name="m_o" valueReference="100" causality="parameter" variability="fixed" description="m_o: mass of the body (riddle) without the unbalance">
      <Real unit="kg" start="400" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="J_co" valueReference="101" causality="parameter" variability="fixed" description="J_co: central moment of inertia of the body">
      <Real unit="kg.m2" start="150" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="m_n" valueReference="102" causality="parameter" variability="fixed" description="m_n: unbalanced mass of the vibrator (11 kg: throw 3.2; 20 kg: throw 5.4)">
      <Real unit="kg" start="11" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="e" valueReference="103" causality="parameter" variability="fixed" description="e: eccentricity of the unbalance">
      <Real unit="m" start="0.1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="J_cn" valueReference="104" causality="calculatedParameter" variability="fixed" initial="calculated" description="J_cn: central moment of inertia of the unbalance with rotor and coupling, J_rotor + 0.3 m_n e^2 (0.123 at 11 kg, 0.15 at 20 kg)">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="H_o" valueReference="105" causality="parameter" variability="fixed" description="H_o: height of the vibrator axis above the mass centre c_o">
      <Real unit="m" start="0.1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="h" valueReference="106" causality="parameter" variability="fixed" description="h: height of the rope attachments above c_o">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="a" valueReference="107" causality="parameter" variability="fixed" description="a: half distance between the rope attachments along the riddle">
      <Real unit="m" start="0.8" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="108" causality="parameter" variability="fixed" description="k: stiffness of each rope spring">
      <Real unit="N/m" start="87600" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="l1" valueReference="109" causality="parameter" variability="fixed" description="l1: length of rope 1 at the static balance point">
      <Real unit="m" start="0.85" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="l2" valueReference="110" causality="parameter" variability="fixed" description="l2: length of rope 2 at the static balance point">
      <Real unit="m" start="0.85" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="beta" valueReference="111" causality="parameter" variability="fixed" description="beta: inclination of the riddle to the horizontal (assumed 15 deg; below atan(mu))">
      <Real unit="rad" displayUnit="deg" start="0.2617993877991494" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="112" causality="parameter" variability="fixed" description="psi: hysteresis (absorption) coefficient of the rope springs (assumed)">
      <Real unit="1" start="0.1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="c" valueReference="113" causality="parameter" variability="fixed" description="c: bearing resistance coefficient of eq. 2g (assumed)">
      <Real unit="N.m.s2" start="0.00023" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="M_r" valueReference="114" causality="parameter" variability="fixed" description="M_r: constant part of the bearing resistance (0.2 or 0.3 for the first-half-turn study)">
      <Real unit="N.m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="feed_ratio" valueReference="115" causality="parameter" variability="fixed" description="feed_ratio: feed mass m_f as a fraction of m_o, split over the columns by feed_share_j and evenly over each column's four layers">
      <Real unit="1" start="0.2" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="k0" valueReference="116" causality="parameter" variability="fixed" description="k0: contact stiffness between the sieve and feed layer 1">
      <Real unit="N/m" start="10000000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k1" valueReference="117" causality="parameter" variability="fixed" description="k1: contact stiffness between neighbouring feed layers">
      <Real unit="N/m" start="10000000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="R" valueReference="118" causality="parameter" variability="fixed" description="R: coefficient of restitution of the impact law (0: plastic)">
      <Real unit="1" start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="mu" valueReference="119" causality="parameter" variability="fixed" description="mu: Coulomb friction coefficient of the feed">
      <Real unit="1" start="0.4" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="d1" valueReference="120" causality="parameter" variability="fixed" description="d1: distance of the inner feed columns from c_o along the riddle (assumed)">
      <Real unit="m" start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="d2" valueReference="121" causality="parameter" variability="fixed" description="d2: distance of the outer feed columns from c_o along the riddle (assumed)">
      <Real unit="m" start="0.9" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="122" causality="parameter" variability="fixed" description="w: depth of the sieve surface below c_o (assumed)">
      <Real unit="m" start="0.15" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="123" causality="parameter" variability="fixed" description="g: gravitational acceleration">
      <Real unit="m/s2" start="9.81" min="0"/>
    </ScalarVariable>

    <!-- integrator settings -->
    <ScalarVariable name="integrator" valueReference="200" causality="parameter" variability="fixed" description="integration method: 1 events, adaptive Runge-Kutta with located switching events and stick modes (accurate); 2 rk4, fixed-step classical Runge-Kutta of step rk4_step (first order across switches; for comparison)">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="tolerance" valueReference="201" causality="parameter" variability="fixed" description="local error tolerance of the events integrator (the tolerance argument of fmi2SetupExperiment is not used: a result depends on the variables only)">
      <Real unit="1" start="1e-06" min="0" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="max_step" valueReference="202" causality="parameter" variability="fixed" description="largest internal step of the events integrator">
      <Real unit="s" start="0.002" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="rk4_step" valueReference="203" causality="parameter" variability="fixed" description="internal step of the rk4 integrator">
      <Real unit="s" start="1e-05" min="1e-08" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="literal_friction" valueReference="204" causality="parameter" variability="fixed" description="the literal form of every non-smooth law, not of friction only (the name is older). true: the contacts' impact law, Coulomb friction, the ropes' hysteresis and the bearing's resistance as the paper writes them, each branch from the sign of a rate with sgn(0) = 0: nothing sticks or holds, no switch is located, and it chatters (the rk4 integrator only; for comparison); false: the modal laws, which hold (a sticking interface, a contact's penetration, a rope's elongation, the bearing at relative rest) and locate their switches">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="t_since" valueReference="205" causality="parameter" variability="tunable" description="from when x_max_since, y_max_since and alpha_max_since count (e.g. the switch-off)">
      <Real unit="s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="A_x" valueReference="60" causality="output" variability="continuous" initial="calculated" description="A_x: amplitude along the riddle, the median of the per-revolution amplitudes (half the peak-to-peak of x after subtracting the chord through its values at the revolution's start and end) over the complete vibrator revolutions that start in the last 2 s (sampled every 0.25 ms from the integrator's dense output, so independent of the communication step; 0 before one completes)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="A_y" valueReference="61" causality="output" variability="continuous" initial="calculated" description="A_y: amplitude normal to the riddle, as A_x for y over the complete vibrator revolutions that start in the last 2 s (sampled every 0.25 ms from the integrator's dense output, so independent of the communication step; 0 before one completes)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="A_x_rev" valueReference="62" causality="output" variability="continuous" initial="calculated" description="amplitude of x over the last complete vibrator revolution (chord-detrended half peak-to-peak, as A_x)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="A_y_rev" valueReference="63" causality="output" variability="continuous" initial="calculated" description="amplitude of y over the last complete vibrator revolution (chord-detrended half peak-to-peak, as A_y)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="omega_mean" valueReference="64" causality="output" variability="continuous" initial="calculated" description="mean speed of the vibrator over the last 2 s (from t = 0 before 2 s)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_transport_mean" valueReference="65" causality="output" variability="continuous" initial="calculated" description="mean transport velocity over the last 2 s: the mean over the four layers of their displacement along the riddle in that time over 2 s, positive down the slope (from t = 0 before 2 s)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_max" valueReference="66" causality="output" variability="continuous" initial="calculated" description="largest |x - x0| since the start, x0 at the rest state (sampled every 0.25 ms and at every communication point, so that it bounds the value there)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_max" valueReference="67" causality="output" variability="continuous" initial="calculated" description="largest |y - y0| since the start, y0 at the rest state (sampled every 0.25 ms and at every communication point, so that it bounds the value there)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_max" valueReference="68" causality="output" variability="continuous" initial="calculated" description="largest |alpha - alpha0| since the start, alpha0 at the rest state (sampled every 0.25 ms and at every communication point, so that it bounds the value there)">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x_max_since" valueReference="69" causality="output" variability="continuous" initial="calculated" description="largest |x - x0| since t_since">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_max_since" valueReference="70" causality="output" variability="continuous" initial="calculated" description="largest |y - y0| since t_since">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_max_since" valueReference="71" causality="output" variability="continuous" initial="calculated" description="largest |alpha - alpha0| since t_since">
      <Real unit="rad"/>
    </ScalarVariable>

    <!-- parameters added after the first release (value references continue after the highest) -->
    <ScalarVariable name="J_rotor" valueReference="206" causality="parameter" variability="fixed" description="J_rotor: moment of inertia of the motor's rotor and the coupling, reduced to the vibrator shaft (assumed; sets J_cn)">
      <Real unit="kg.m2" start="0.09" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="d0" valueReference="207" causality="parameter" variability="fixed" description="d0: offset of the feed columns' centre from c_o along the riddle, positive up the slope towards the feed end (0: the paper's layout, symmetric about c_o; the columns' levers are d0 -+ d2, d0 -+ d1)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="preset" valueReference="208" causality="parameter" variability="fixed" description="preset: a named set of screen parameters, applied when set (logged under logEvents). 0: the defaults (the start values); 1: paper_fit, fitted to the paper's Tables 1-2, steady amplitudes and coasting times (its drive constants are the motor FMU's, which the project's main job sets with its scenario paper_fit). It sets every parameter some preset covers (0: back to the defaults); parameters set after it change them further">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="feed_share1" valueReference="209" causality="parameter" variability="fixed" description="feed_share_1: the share of the feed that column 1 (at the discharge end) carries, its elements each feed_share_1·feed_ratio·m_o/4; the shares must sum to 1 (checked when initialization ends)">
      <Real unit="1" start="0.25" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="feed_share2" valueReference="210" causality="parameter" variability="fixed" description="feed_share_2: the share of the feed that column 2 carries, its elements each feed_share_2·feed_ratio·m_o/4; the shares must sum to 1 (checked when initialization ends)">
      <Real unit="1" start="0.25" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="feed_share3" valueReference="211" causality="parameter" variability="fixed" description="feed_share_3: the share of the feed that column 3 carries, its elements each feed_share_3·feed_ratio·m_o/4; the shares must sum to 1 (checked when initialization ends)">
      <Real unit="1" start="0.25" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="feed_share4" valueReference="212" causality="parameter" variability="fixed" description="feed_share_4: the share of the feed that column 4 (at the feed end) carries, its elements each feed_share_4·feed_ratio·m_o/4; the shares must sum to 1 (checked when initialization ends)">
      <Real unit="1" start="0.25" min="0" max="1"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies="1 2 3"/>
      <Unknown index="13" dependencies="1 2 3"/>
      <Unknown index="14" dependencies="1 2 3"/>
      <Unknown index="15" dependencies="1 2 3"/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies="47 49 52 53 54 55 56 57 58 62 69 70 90 91 92 93 94 95"/>
      <Unknown index="5" dependencies="47 49 52 53 54 55 56 57 58 62 69 70 90 91 92 93 94 95"/>
      <Unknown index="6" dependencies="47 49 52 53 54 55 56 57 58 62 69 70 90 91 92 93 94 95"/>
      <Unknown index="7" dependencies="58"/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies="1 2 3 47 49 52 53 54 55 56 57 58 59 62 69 70 75 90 91 92 93 94 95"/>
      <Unknown index="13" dependencies="1 2 3 47 49 52 53 54 55 56 57 58 59 62 69 70 75 90 91 92 93 94 95"/>
      <Unknown index="14" dependencies="1 2 3 47 48 49 50 52 58 59 62 65 69 70 75 89 90 91 92 93 94 95"/>
      <Unknown index="15" dependencies="1 2 3 47 58 62 65 70 75 92 93 94 95"/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies="47 49 50 52 53 54 55 56 57 58 62 63 64 69 70 90 91 92 93 94 95"/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies="47 49 52 53 54 55 56 57 58 62 63 68 69 70 90 91 92 93 94 95"/>
      <Unknown index="28" dependencies="47 49 52 53 54 55 56 57 58 62 63 67 69 70 90 91 92 93 94 95"/>
      <Unknown index="29" dependencies="47 49 52 53 54 55 56 57 58 62 63 67 69 70 90 91 92 93 94 95"/>
      <Unknown index="30" dependencies="47 49 52 53 54 55 56 57 58 62 63 68 69 70 90 91 92 93 94 95"/>
      <Unknown index="31" dependencies="47 49 52 53 54 55 56 57 58 62 63 64 68 69 70 90 91 92 93 94 95"/>
      <Unknown index="32" dependencies="47 49 52 53 54 55 56 57 58 62 63 64 67 69 70 90 91 92 93 94 95"/>
      <Unknown index="33" dependencies="47 49 52 53 54 55 56 57 58 62 63 64 67 69 70 90 91 92 93 94 95"/>
      <Unknown index="34" dependencies="47 49 52 53 54 55 56 57 58 62 63 64 68 69 70 90 91 92 93 94 95"/>
      <Unknown index="35" dependencies="47 49 52 53 54 55 56 57 58 62 63 64 68 69 70 90 91 92 93 94 95"/>
      <Unknown index="36" dependencies="47 49 52 53 54 55 56 57 58 62 63 64 67 69 70 90 91 92 93 94 95"/>
      <Unknown index="37" dependencies="47 49 52 53 54 55 56 57 58 62 63 64 67 69 70 90 91 92 93 94 95"/>
      <Unknown index="38" dependencies="47 49 52 53 54 55 56 57 58 62 63 64 68 69 70 90 91 92 93 94 95"/>
      <Unknown index="39" dependencies="47 49 52 53 54 55 56 57 58 62 63 64 68 69 70 90 91 92 93 94 95"/>
      <Unknown index="40" dependencies="47 49 52 53 54 55 56 57 58 62 63 64 67 69 70 90 91 92 93 94 95"/>
      <Unknown index="41" dependencies="47 49 52 53 54 55 56 57 58 62 63 64 67 69 70 90 91 92 93 94 95"/>
      <Unknown index="42" dependencies="47 49 52 53 54 55 56 57 58 62 63 64 68 69 70 90 91 92 93 94 95"/>
      <Unknown index="43" dependencies="47 49 52 53 54 55 56 57 58 62 68 69 70 90 91 92 93 94 95"/>
      <Unknown index="44" dependencies="47 49 52 53 54 55 56 57 58 62 67 69 70 90 91 92 93 94 95"/>
      <Unknown index="45" dependencies="47 49 52 53 54 55 56 57 58 62 67 69 70 90 91 92 93 94 95"/>
      <Unknown index="46" dependencies="47 49 52 53 54 55 56 57 58 62 68 69 70 90 91 92 93 94 95"/>
      <Unknown index="51" dependencies="49 50 89 91"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
