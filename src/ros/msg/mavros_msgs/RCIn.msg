# The RC receiver's channels, as MAVROS publishes them on /mavros/rc/in (wire-compatible
# definition).
std_msgs/Header header
uint8 rssi
uint16[] channels       # PWM, microseconds
