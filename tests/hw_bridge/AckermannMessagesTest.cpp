// The ackermann_msgs headers generated at build time must carry the MD5 sums the MuSHR cars' mux checks on
// connection, and serialise as ROS 1 does (five float32 after the header).
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include <ackermann_msgs/AckermannDriveStamped.h>
#include <ros/serialization.h>

namespace
{
    TEST(AckermannMessages, Md5SumsMatchTheCars)
    {
        EXPECT_STREQ(ros::message_traits::md5sum<ackermann_msgs::AckermannDriveStamped>(),
                     "1fd5d7f58889cefd44d29f6653240d0c");
        EXPECT_STREQ(ros::message_traits::md5sum<ackermann_msgs::AckermannDrive>(), "3512e91b48d69674a0e86fadf1ea8231");
        EXPECT_STREQ(ros::message_traits::datatype<ackermann_msgs::AckermannDriveStamped>(),
                     "ackermann_msgs/AckermannDriveStamped");
    }

    TEST(AckermannMessages, SerialisesFiveFloatsAfterTheHeader)
    {
        ackermann_msgs::AckermannDriveStamped message;
        message.header.frame_id = "base_link";
        message.drive.speed = 0.4f;
        message.drive.steering_angle = -0.2f;
        // Header: seq (4) + stamp (8) + frame_id (4 + 9); drive: 5 x 4.
        EXPECT_EQ(ros::serialization::serializationLength(message), 4u + 8u + 4u + 9u + 20u);
        std::vector<std::uint8_t> buffer(ros::serialization::serializationLength(message));
        ros::serialization::OStream out(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
        ros::serialization::serialize(out, message);
        ackermann_msgs::AckermannDriveStamped back;
        ros::serialization::IStream in(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
        ros::serialization::deserialize(in, back);
        EXPECT_EQ(back.header.frame_id, "base_link");
        EXPECT_FLOAT_EQ(back.drive.speed, 0.4f);
        EXPECT_FLOAT_EQ(back.drive.steering_angle, -0.2f);
        float speed = 0.0f;
        std::memcpy(&speed, buffer.data() + 25 + 8, sizeof speed);  // steering_angle, steering_angle_velocity, speed
        EXPECT_FLOAT_EQ(speed, 0.4f);
    }
}  // namespace
