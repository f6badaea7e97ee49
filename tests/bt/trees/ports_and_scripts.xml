<?xml version="1.0" encoding="UTF-8"?>
<!-- Tutorial styles 3 and 4: ports remapped through the blackboard, Script and
     ScriptCondition with registered enums, and a single BehaviorTree without ID. -->
<root BTCPP_format="4">
  <BehaviorTree>
    <Sequence>
      <Script code=" speed := 2.5; lane := LEFT; greeting := 'hi' "/>
      <ComputeRoute goal="{goal}" route="{route}"/>
      <SetBlackboard value="{route}" output_key="planned"/>
      <FollowRoute path="{planned}" speed="{speed}"/>
      <ScriptCondition code="lane == LEFT &amp;&amp; speed &gt; 2"/>
      <Precondition if="greeting != ''" else="FAILURE">
        <Announce text="{greeting}"/>
      </Precondition>
    </Sequence>
  </BehaviorTree>
</root>
