// The one spelling of the paths that name parts of a grasp: formatting and parsing round-trip,
// and text that names no part is refused, whatever it looks like.
#include "model/PartPath.h"

#include <gtest/gtest.h>

using namespace prehensile;

TEST(PartPath, FormatsAsTheProjectFileDoes)
{
    EXPECT_EQ(fingerPath(3), "fingers[3]");
    EXPECT_EQ(jointPath(1, 0), "fingers[1].joints[0]");
    EXPECT_EQ(contactPath(1, 2, 4), "fingers[1].joints[2].contacts[4]");
    EXPECT_EQ(contactPath(1, -1, 0), "fingers[1].contacts[0]");
    EXPECT_EQ(outlineHandlePath(2), "outline.handles[2]");
}

TEST(PartPath, EveryKindOfPartRoundTrips)
{
    using Kind = PartAddress::Kind;
    const PartAddress parts[] = {
        {.kind = Kind::Object},
        {.kind = Kind::Finger, .finger = 4},
        {.kind = Kind::Joint, .finger = 1, .joint = 3},
        {.kind = Kind::LinkEnd, .finger = 0, .joint = 2},
        {.kind = Kind::Contact, .finger = 2, .joint = 1, .contact = 7},
        {.kind = Kind::Contact, .finger = 2, .joint = -1, .contact = 0},
        {.kind = Kind::OutlineHandle, .handle = 255},
    };
    for (const PartAddress& p : parts) {
        const std::string text = partPath(p);
        const std::optional<PartAddress> back = parsePartPath(text);
        ASSERT_TRUE(back.has_value()) << text;
        EXPECT_EQ(*back, p) << text;
    }
    EXPECT_EQ(partPath(*parsePartPath("fingers[10].joints[0].contacts[1]")), "fingers[10].joints[0].contacts[1]");
}

TEST(PartPath, TextThatNamesNoPartIsRefused)
{
    for (const char* text : {"",
                             "objects",
                             "object.pose",
                             "object[0]",
                             "fingers",
                             "fingers[]",
                             "fingers[-1]",
                             "fingers[1x]",
                             "fingers[0] ",
                             " fingers[0]",
                             "fingers[0].",
                             "fingers[0].joint[0]",
                             "fingers[0].joints",
                             "fingers[0].joints[1].end.contacts[0]",
                             "fingers[0].joints[1].ends",
                             "fingers[0].contacts[0].kappa_o",
                             "fingers[0].base",
                             "outline",
                             "outline.handles",
                             "outline.handles[1].x",
                             "fingers[99999999999999999999]",
                             "fingers[2147483648]",
                             "fingers[0]..joints[0]"}) {
        EXPECT_FALSE(parsePartPath(text).has_value()) << '"' << text << '"';
    }
}

TEST(PartPath, SplittingNamesThePartThatDoesNotParse)
{
    std::vector<PathPart> parts;
    std::string error;
    ASSERT_TRUE(splitPath("fingers[1].joints[0].contacts[2].kappa_o", parts, error)) << error;
    ASSERT_EQ(parts.size(), 4u);
    EXPECT_EQ(parts[0].key, "fingers");
    EXPECT_EQ(parts[0].index, 1u);
    EXPECT_EQ(parts[3].key, "kappa_o");
    EXPECT_FALSE(parts[3].index.has_value());
    parts.clear();
    EXPECT_FALSE(splitPath("fingers[1].joints[x].q0", parts, error));
    EXPECT_EQ(error, "fingers[1].joints[x]: expected a non-negative index in brackets, as in joints[0]");
    parts.clear();
    EXPECT_FALSE(splitPath("", parts, error));
    EXPECT_EQ(error, "parameter path: the path is empty");
}
