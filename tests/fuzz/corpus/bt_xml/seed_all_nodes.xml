<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="top">
      <Fallback><A/><B/></Fallback>
      <ReactiveSequence><C/><D/></ReactiveSequence>
      <ReactiveFallback><C/><D/></ReactiveFallback>
      <SequenceWithMemory><A/><B/></SequenceWithMemory>
      <Parallel success_count="2" failure_count="-1"><A/><B/><C/></Parallel>
      <ParallelAll max_failures="2"><A/><B/></ParallelAll>
      <IfThenElse><C/><A/><B/></IfThenElse>
      <WhileDoElse><C/><A/><B/></WhileDoElse>
      <Switch2 variable="{v}" case_1="1" case_2="2"><A/><B/><C/></Switch2>
      <Inverter><A/></Inverter>
      <ForceSuccess><A/></ForceSuccess>
      <ForceFailure><A/></ForceFailure>
      <Repeat num_cycles="3"><A/></Repeat>
      <RetryUntilSuccessful num_attempts="-1"><A/></RetryUntilSuccessful>
      <KeepRunningUntilFailure><A/></KeepRunningUntilFailure>
      <RunOnce then_skip="false"><A/></RunOnce>
      <Timeout msec="500"><A/></Timeout>
      <Delay delay_msec="250"><A/></Delay>
      <ForceRunning><A/></ForceRunning>
      <SetBlackboard value="2" output_key="{v}"/>
      <Sleep msec="100"/>
      <SubTree ID="Sub" x="{v}" _autoremap="true"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub"><Action ID="Act" goal="{x}"/></BehaviorTree>
  <TreeNodesModel><Action ID="Act"/></TreeNodesModel>
</root>
