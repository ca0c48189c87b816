<?xml version="1.0" encoding="UTF-8"?>
<!-- The FMI interface of the InductionMotor FMU, the one source of truth for its variables:
     build.rs generates the value references, start values and settable states from it, and the
     GUID is a hash of this text (crates/fmi2-export/README.md). Variables connect to the
     SuspendedScreen FMU name to name: its omega to this omega, this M to its M. The two
     selectors are Integers, not Enumerations, so that every importer (libcosim too) sees them. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="InductionMotor"
  guid="@GUID@"
  description="Three-phase squirrel-cage induction motor driving a shaft of given speed: the static Kloss characteristic or the dq model with a single-cage or a double-cage rotor, under a supply program (direct-on-line or V/f ramp start, switch-off, DC-injection braking)"
  version="0.5.1"
  generationTool="induction-motor-fmu build.rs"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="InductionMotor"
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
    <Unit name="A"><BaseUnit A="1"/></Unit>
    <Unit name="H"><BaseUnit kg="1" m="2" s="-2" A="-2"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="Ohm"><BaseUnit kg="1" m="2" s="-3" A="-2"/></Unit>
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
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

  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.02"/>

  <ModelVariables>
    <ScalarVariable name="omega" valueReference="1" causality="input" variability="continuous" description="omega: shaft speed, rad/s, positive in the sense of phi (the screen's vibrator speed)">
      <Real unit="rad/s" displayUnit="rpm" start="0" min="-10000" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="M" valueReference="2" causality="output" variability="continuous" description="M: electromagnetic moment on the shaft, positive in the sense of phi">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="I_s" valueReference="3" causality="output" variability="continuous" description="I_s: stator current, A rms of a balanced phase current (dq model; 0 for the Kloss model, a moment law without a current)">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="P_el" valueReference="4" causality="output" variability="continuous" description="P_el: electrical power drawn from the supply (dq model); for the Kloss model the air-gap power M times the field speed">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="drive_model" valueReference="100" causality="parameter" variability="fixed" description="drive model: 1 kloss, the static characteristic M = 2·M_k·s·s_k/(s² + s_k²); 2 dq, the fifth-order induction machine in the stationary frame with a single-cage rotor (R_s … p); 3 double cage, the dq machine with a double-cage rotor that meets the data sheet's starting moment (double_R_s … double_p; the default)">
      <Integer start="3" min="1" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="sense" valueReference="101" causality="parameter" variability="fixed" description="drive sense: -1 negative, the field turns with phi decreasing (the screen's default sense of rotation); 1 positive (0 is rejected)">
      <Integer start="-1" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="t_on" valueReference="110" causality="parameter" variability="fixed" description="t_on: switch-on time of the supply">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_off" valueReference="111" causality="parameter" variability="tunable" description="t_off: switch-off time of the supply (not before t_on)">
      <Real unit="s" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="t_ramp" valueReference="112" causality="parameter" variability="fixed" description="t_ramp: duration of the V/f frequency ramp from 0 to f at start; 0: direct-on-line">
      <Real unit="s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="boost" valueReference="113" causality="parameter" variability="fixed" description="boost: voltage at zero frequency on the ramp as a fraction of rated (compensates the stator resistance)">
      <Real unit="1" start="0.05" min="0" max="0.999"/>
    </ScalarVariable>
    <ScalarVariable name="U_dc" valueReference="114" causality="parameter" variability="fixed" description="U_dc: DC-injection braking voltage between one terminal and the other two joined">
      <Real unit="V" start="40" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_dc" valueReference="115" causality="parameter" variability="fixed" description="t_dc: duration of DC-injection braking right after t_off; 0: free coasting">
      <Real unit="s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_s" valueReference="120" causality="parameter" variability="fixed" description="|omega_s|: synchronous speed of the Kloss characteristic at rated frequency (magnitude)">
      <Real unit="rad/s" displayUnit="rpm" start="104.72" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="M_k" valueReference="121" causality="parameter" variability="fixed" description="|M_k|: breakdown moment of the Kloss characteristic (magnitude)">
      <Real unit="N.m" start="60" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="s_k" valueReference="122" causality="parameter" variability="fixed" description="s_k: breakdown slip of the Kloss characteristic">
      <Real unit="1" start="0.25" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="R_s" valueReference="130" causality="parameter" variability="fixed" description="R_s: stator resistance per phase (star equivalent), single cage">
      <Real unit="Ohm" start="1.9" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="R_r" valueReference="131" causality="parameter" variability="fixed" description="R_r: rotor resistance per phase, referred to the stator, single cage">
      <Real unit="Ohm" start="1.59" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="L_ls" valueReference="132" causality="parameter" variability="fixed" description="L_ls: stator leakage inductance per phase, single cage">
      <Real unit="H" start="0.0119" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="L_lr" valueReference="133" causality="parameter" variability="fixed" description="L_lr: rotor leakage inductance per phase, referred to the stator, single cage">
      <Real unit="H" start="0.0119" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="L_m" valueReference="134" causality="parameter" variability="fixed" description="L_m: magnetising inductance per phase, single cage">
      <Real unit="H" start="0.173" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="p" valueReference="135" causality="parameter" variability="fixed" description="p: number of pole pairs, single cage">
      <Integer start="3" min="1" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="U" valueReference="136" causality="parameter" variability="fixed" description="U: line-to-line supply voltage, rms">
      <Real unit="V" start="380" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="f" valueReference="137" causality="parameter" variability="fixed" description="f: supply frequency">
      <Real unit="Hz" start="50" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="double_R_s" valueReference="140" causality="parameter" variability="fixed" description="R_s: stator resistance per phase (star equivalent), double cage">
      <Real unit="Ohm" start="1.9" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="double_L_ls" valueReference="141" causality="parameter" variability="fixed" description="L_ls: stator leakage inductance per phase, double cage">
      <Real unit="H" start="0.0119" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="double_L_m" valueReference="142" causality="parameter" variability="fixed" description="L_m: magnetising inductance per phase, double cage">
      <Real unit="H" start="0.173" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="double_R_r1" valueReference="143" causality="parameter" variability="fixed" description="R_r1: resistance of the outer (starting) cage per phase, referred to the stator, double cage">
      <Real unit="Ohm" start="3.25" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="double_L_lr1" valueReference="144" causality="parameter" variability="fixed" description="L_lr1: leakage inductance of the outer (starting) cage per phase, referred to the stator, double cage">
      <Real unit="H" start="0.0061" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="double_R_r2" valueReference="145" causality="parameter" variability="fixed" description="R_r2: resistance of the inner (running) cage per phase, referred to the stator, double cage">
      <Real unit="Ohm" start="2.70" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="double_L_lr2" valueReference="146" causality="parameter" variability="fixed" description="L_lr2: leakage inductance of the inner (running) cage per phase, referred to the stator, double cage">
      <Real unit="H" start="0.0393" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="double_p" valueReference="147" causality="parameter" variability="fixed" description="p: number of pole pairs, double cage">
      <Integer start="3" min="1" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="M_peak" valueReference="20" causality="output" variability="continuous" initial="calculated" description="largest |M| since the start (sampled every 0.25 ms inside each step, so independent of the communication step, and at every communication point, so that it bounds the value read there)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="I_s_peak" valueReference="21" causality="output" variability="continuous" initial="calculated" description="largest I_s since the start (sampled every 0.25 ms inside each step, so independent of the communication step, and at every communication point, so that it bounds the value read there)">
      <Real unit="A"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="1"/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies="1"/>
      <Unknown index="32" dependencies="1"/>
      <Unknown index="33" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="1 5 6 7 8 9 11 12 13 14 15 16 17 19 20 21"/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies="1 5 6 7 8 9 13 14 15"/>
      <Unknown index="32" dependencies="1 5 6 7 8 9 11 12 13 14 15 16 17 19 20 21"/>
      <Unknown index="33" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
