<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Switch2 variable="{mode}" case_1="inspect" case_2="deliver">
      <Inspect/>
      <Deliver/>
      <Idle/>
    </Switch2>
  </BehaviorTree>
</root>
