# The recoveries of the recovery layer's tests (tests/recovery_layer/test_world).
recoveries:
  - name: wait
    retry: {delay: 0.05}
  - name: open_door
    service: {name: /test_world/open_door, type: std_srvs/Trigger, timeout: 5.0}
  - name: ask
    say: {text: "Please let me pass.", wait: 0.3}
  - name: push
    action: {server: /test_world/push, type: actionlib/TestAction, goal: {goal: 1}, timeout: 5.0}
  - name: horn
    topic: {name: /test_world/horn, type: std_msgs/String, message: {data: beep}, wait: 0.1}
