<?xml version="1.0" encoding="utf-8"?>
<!-- The screen and the motor coupled in the OSP co-simulation engine (libcosim): the screen's
     vibrator speed to the motor, the motor's moment to the screen, at a fixed step of 1 ms
     (libcosim keeps time in integer nanoseconds: 1 000 000 ns). screen_fmu.libcosim (the command
     `screen-fmu libcosim`) loads this file, sets the start values of a scenario and may override
     the step. The sources are the FMUs packaged by scripts/build-fmus, relative to this file in
     a checkout; screen_fmu.libcosim replaces them by the FMUs it finds (screen_fmu.paths). -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.001</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="screen" source="../../target/fmu/SuspendedScreen.fmu"/>
    <Simulator name="motor" source="../../target/fmu/InductionMotor.fmu"/>
  </Simulators>
  <Connections>
    <VariableConnection>
      <Variable simulator="screen" name="omega"/>
      <Variable simulator="motor" name="omega"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="motor" name="M"/>
      <Variable simulator="screen" name="M"/>
    </VariableConnection>
  </Connections>
</OspSystemStructure>
