# A chunk of raw audio (thesis 3.4): 16 kHz mono int16 little-endian PCM. The chunks of one
# utterance end with end_of_utterance set, which has the listener recognise them.
std_msgs/Header header
uint32 sample_rate               # Hz; the listener takes 16000
uint8[] data                     # int16 samples, little-endian
bool end_of_utterance
