<?xml version="1.0" encoding="UTF-8"?>
<!-- Tutorial style 7: reactive controls over an asynchronous action, Switch over an enum,
     a Timeout on injected time, a loop over a queue and a TryCatch cleanup. -->
<root BTCPP_format="4" main_tree_to_execute="Watch">
  <BehaviorTree ID="Watch">
    <Sequence>
      <ReactiveSequence name="guarded_move">
        <BatteryOk/>
        <Timeout msec="250"><MoveArm/></Timeout>
      </ReactiveSequence>
      <Switch2 variable="{mode}" case_1="SURVEY" case_2="RETURN">
        <Survey/>
        <ReturnHome/>
        <Idle/>
      </Switch2>
      <TryCatch>
        <LoopString queue="north;east" value="{side}">
          <ScanSide side="{side}"/>
        </LoopString>
        <Cleanup/>
      </TryCatch>
    </Sequence>
  </BehaviorTree>
</root>
